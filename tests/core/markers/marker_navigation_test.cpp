#include "markers/code_visibility.hpp"
#include "markers/global_map.hpp"
#include "markers/marker_navigation.hpp"
#include "synthetic_marker_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace waymark;
using namespace waymark::testing;

namespace {

constexpr double kHfov = 60.9 * kPi / 180;

// The corridor's global map, expressed in world coordinates (the first point's frame moved
// back onto the world) so destinations read as world points.
GlobalMap corridorMap() {
    std::vector<LocalMap> locals;
    for (const auto& [name, pose] : corridorPoints())
        locals.push_back(localMapFromWorld(name, pose, corridorCodes()));
    GlobalMap g = assembleGlobalMaps(locals).at(0);
    const Pose2 origin = corridorPoints()[0].second;
    for (auto& [name, pose] : g.observation_points)
        pose = origin * pose;
    for (auto& [label, code] : g.codes)
        code.pose = origin * code.pose;
    return g;
}

// A humanoid that walks with wear: per move, heading error bias + N(0, heading_sd) and
// distance scale x (1 + N(0, distance_sd)); its camera sees codes within 2.5 m and pi/4.
struct SimRobot {
    Pose2 truth;
    double heading_bias = 0.0, heading_sd = 0.0, distance_scale = 1.0, distance_sd = 0.0;
    std::mt19937 rng{42};
    std::vector<double> head_yaws;

    std::vector<CodeInBody> look(double head_yaw) {
        head_yaws.push_back(head_yaw);
        return codesSeen(truth, head_yaw, corridorCodes(), kHfov, 2.5, kPi / 4);
    }
    void move(double turn, double distance) {
        std::normal_distribution<double> n(0.0, 1.0);
        const double heading = wrapAngle(truth.theta + turn + heading_bias + heading_sd * n(rng));
        const double d = distance * distance_scale * (1.0 + distance_sd * n(rng));
        truth = Pose2(truth.t + d * Eigen::Vector2d(std::cos(heading), std::sin(heading)), heading);
    }
};

MarkerNavResult drive(SimRobot& robot, const Eigen::Vector2d& goal, const MarkerNavParams& p,
                      const GlobalMap& map) {
    return navigateMarkers(
        map, std::nullopt, goal, p, [&](double yaw) { return robot.look(yaw); },
        [&](double turn, double d) { robot.move(turn, d); });
}

} // namespace

TEST(MarkerNavigation, ActionsOfTheStateMachine) {
    const GlobalMap map = corridorMap();
    MarkerNavParams p;
    EXPECT_EQ(nextMarkerAction(map, std::nullopt, {5, 0}, p).kind, MarkerNavActionKind::Relocalize);
    EXPECT_EQ(nextMarkerAction(map, Pose2(4.95, 0.05, 1.0), {5, 0}, p).kind,
              MarkerNavActionKind::Arrived);
    // On the start point facing away from the goal: the start point is reached, so the next
    // point of the shortest path (P4: start and P4 both see A02, a shorter chain than through
    // P2 and P3), straight behind: a half turn, walk 0.75 m, and look at a code that is
    // visible from where the move ends.
    const MarkerNavAction a = nextMarkerAction(map, Pose2(0.3, 0.0, kPi), {5, 0}, p);
    ASSERT_EQ(a.kind, MarkerNavActionKind::Move);
    EXPECT_EQ(a.plan->path, (std::vector<std::string>{"start", "P4", "end"}));
    EXPECT_EQ(*a.plan->target_point, "P4");
    EXPECT_NEAR(std::abs(a.turn), kPi, 1e-9);
    EXPECT_DOUBLE_EQ(a.distance, 0.75);
    ASSERT_TRUE(a.look_at);
    const auto& code = map.codes.at(*a.look_at);
    const Eigen::Vector2d to_code = code.pose.t - a.expected_pose.t;
    EXPECT_NEAR(angleDiff(std::atan2(to_code.y(), to_code.x()), a.expected_pose.theta), a.head_yaw,
                1e-12);
    EXPECT_LE(to_code.norm(), 2.5);
    // Short of the target: the last move is exactly the rest.
    const MarkerNavAction last = nextMarkerAction(map, Pose2(4.7, 0.0, 0.0), {5, 0}, p);
    EXPECT_NEAR(last.distance, 0.3, 1e-9);
    // A map without points: no path.
    EXPECT_EQ(nextMarkerAction(GlobalMap{}, Pose2(), {5, 0}, p).kind, MarkerNavActionKind::NoPath);
}

TEST(MarkerNavigation, HeadYawLimitIsRespected) {
    const GlobalMap map = corridorMap();
    MarkerNavParams p;
    p.head_yaw_limit = kPi / 4;
    for (double y : sweepYaws(p))
        EXPECT_LE(std::abs(y), kPi / 4 + 1e-12);
    SimRobot robot;
    robot.truth = Pose2(0.0, 0.0, 0.0);
    const MarkerNavResult r = drive(robot, {5.0, 0.0}, p, map);
    EXPECT_TRUE(r.reached) << r.failure;
    for (double y : robot.head_yaws)
        EXPECT_LE(std::abs(y), kPi / 4 + 1e-12);
}

// Perfect walk and camera: the robot reaches the goal 5 m ahead along a nearly straight path.
TEST(MarkerNavigation, CorridorNoiseFree) {
    const GlobalMap map = corridorMap();
    SimRobot robot;
    robot.truth = Pose2(0.0, 0.0, 0.0);
    const MarkerNavResult r = drive(robot, {5.0, 0.0}, MarkerNavParams{}, map);
    ASSERT_TRUE(r.reached) << r.failure;
    EXPECT_FALSE(r.arrived_blind);
    EXPECT_LT((robot.truth.t - Eigen::Vector2d(5.0, 0.0)).norm(), 0.1);
    const double path_error_pct = 100.0 * (r.estimated_path_m - 5.0) / 5.0;
    EXPECT_LT(path_error_pct, 5.0);
    EXPECT_EQ(r.sweeps, 1); // only the initial localization sweeps
    std::cout << "noise-free: moves " << r.moves << ", looks " << r.looks << ", path error "
              << path_error_pct << " %\n";
}

// Worn robots (heading bias and noise, short steps), seeded: still reached, every time.
TEST(MarkerNavigation, CorridorWithWear) {
    const GlobalMap map = corridorMap();
    double total_error = 0.0;
    int runs = 0;
    for (unsigned seed = 1; seed <= 5; ++seed)
        for (double bias : {0.05, -0.12}) {
            SimRobot robot;
            robot.rng.seed(seed);
            robot.heading_bias = bias;
            robot.heading_sd = 0.08;
            robot.distance_scale = 0.9;
            robot.distance_sd = 0.1;
            robot.truth = Pose2(0.0, 0.0, 0.0);
            const MarkerNavResult r = drive(robot, {5.0, 0.0}, MarkerNavParams{}, map);
            ASSERT_TRUE(r.reached) << "seed " << seed << " bias " << bias << ": " << r.failure;
            EXPECT_LT((robot.truth.t - Eigen::Vector2d(5.0, 0.0)).norm(), 0.1);
            total_error += 100.0 * (r.estimated_path_m - 5.0) / 5.0;
            ++runs;
        }
    std::cout << "wear: mean path error " << total_error / runs << " % over " << runs << " runs\n";
}

// Kidnapped after the third move (carried 1.5 m back and turned): re-planning from the next
// fix still brings it to the goal.
TEST(MarkerNavigation, ToleratesKidnapping) {
    const GlobalMap map = corridorMap();
    SimRobot robot;
    robot.truth = Pose2(0.0, 0.0, 0.0);
    int moves = 0;
    const MarkerNavResult r = navigateMarkers(
        map, std::nullopt, {5.0, 0.0}, MarkerNavParams{},
        [&](double yaw) { return robot.look(yaw); },
        [&](double turn, double d) {
            robot.move(turn, d);
            if (++moves == 3)
                robot.truth = Pose2(robot.truth.t - Eigen::Vector2d(1.5, 0.3), 2.0);
        });
    ASSERT_TRUE(r.reached) << r.failure;
    EXPECT_LT((robot.truth.t - Eigen::Vector2d(5.0, 0.0)).norm(), 0.1);
}

// Nothing mapped in view anywhere: a full sweep fails and the driver says it is lost.
TEST(MarkerNavigation, LostWhenNoCodeIsSeen) {
    const GlobalMap map = corridorMap();
    const MarkerNavResult r = navigateMarkers(
        map, std::nullopt, {5.0, 0.0}, MarkerNavParams{},
        [](double) { return std::vector<CodeInBody>{}; }, [](double, double) {});
    EXPECT_FALSE(r.reached);
    EXPECT_NE(r.failure.find("lost"), std::string::npos);
    EXPECT_EQ(r.looks, int(sweepYaws(MarkerNavParams{}).size()));
}

// Arrival is confirmed: once a fix puts the robot within the tolerance, it looks at the best
// code confirm_looks times from there and averages; only then is it done.
TEST(MarkerNavigation, ArrivalIsConfirmedByAveragedImages) {
    const GlobalMap map = corridorMap();
    SimRobot robot;
    robot.truth = Pose2(0.0, 0.0, 0.0);
    MarkerNavParams params;
    params.confirm_looks = 4;
    params.confirm_views = 1;
    const MarkerNavResult r = drive(robot, {5.0, 0.0}, params, map);
    ASSERT_TRUE(r.reached) << r.failure;
    // One view: the last four images share one head yaw (the confirming code), after the last
    // move.
    ASSERT_GE(robot.head_yaws.size(), 5u);
    const auto n = robot.head_yaws.size();
    for (size_t i = n - 4; i < n; ++i)
        EXPECT_EQ(robot.head_yaws[i], robot.head_yaws[n - 1]);
    EXPECT_FALSE(r.estimates.back().label.empty());
    EXPECT_EQ(r.estimates.back().move, r.moves);
    // Without confirmation the first fix within the tolerance ends it: fewer images.
    SimRobot quick;
    quick.truth = Pose2(0.0, 0.0, 0.0);
    params.confirm_looks = 0;
    const MarkerNavResult q = drive(quick, {5.0, 0.0}, params, map);
    ASSERT_TRUE(q.reached);
    EXPECT_EQ(q.looks, r.looks - 4);
}

// Every code's face read 3 degrees turned (a bias one image's fix carries into its heading, and
// the heading into the position at the code's distance): a confirmation over three views at
// different head yaws is held by the codes' positions, one view is not.
TEST(MarkerNavigation, ArrivalIsConfirmedOverSeveralViews) {
    const GlobalMap map = corridorMap();
    const Eigen::Vector2d goal(5.0, 0.0);
    const auto arrivalError = [&](int views, std::vector<double>* yaws) {
        SimRobot robot;
        robot.truth = Pose2(0.0, 0.0, 0.0);
        MarkerNavParams params;
        params.confirm_views = views;
        const MarkerNavResult r = navigateMarkers(
            map, std::nullopt, goal, params,
            [&](double yaw) {
                auto seen = robot.look(yaw);
                for (CodeInBody& c : seen)
                    c.pose.theta += 3.0 * kPi / 180;
                return seen;
            },
            [&](double turn, double d) { robot.move(turn, d); });
        EXPECT_TRUE(r.reached) << r.failure;
        if (yaws)
            *yaws = robot.head_yaws;
        return (r.estimates.back().pose.t - robot.truth.t).norm();
    };
    std::vector<double> yaws;
    const double one = arrivalError(1, nullptr);
    const double three = arrivalError(3, &yaws);
    // The last confirmation looked where confirmationYaws says, in turn.
    ASSERT_GE(yaws.size(), 4u);
    const std::vector<double> last(yaws.end() - 4, yaws.end());
    EXPECT_GE(std::abs(*std::max_element(last.begin(), last.end()) -
                       *std::min_element(last.begin(), last.end())),
              0.5);
    EXPECT_LT(three, 0.5 * one) << "three views " << three << " m, one view " << one << " m";
}

// A robot that can no longer read a code where the fixes put it within the tolerance fails:
// a mission is never done on an unconfirmed arrival.
TEST(MarkerNavigation, AnUnconfirmedArrivalFails) {
    const GlobalMap map = corridorMap();
    SimRobot robot;
    robot.truth = Pose2(0.0, 0.0, 0.0);
    const Eigen::Vector2d goal(5.0, 0.0);
    const MarkerNavResult r = navigateMarkers(
        map, std::nullopt, goal, MarkerNavParams{},
        [&](double yaw) {
            // Blind once near the goal (the light went out, say).
            if ((robot.truth.t - goal).norm() < 0.5)
                return std::vector<CodeInBody>{};
            return robot.look(yaw);
        },
        [&](double turn, double d) { robot.move(turn, d); });
    EXPECT_FALSE(r.reached);
    EXPECT_NE(r.failure.find("arrival not confirmed"), std::string::npos) << r.failure;
}

// Within approach_average_m of the goal, one image's fix is as far off as the move left: the
// navigator averages confirm_looks images before it moves (else it dithers about the goal).
TEST(MarkerNavigation, TheLastStepsStartFromAveragedFixes) {
    const GlobalMap map = corridorMap();
    MarkerNavParams p;
    MarkerNavigator near(map, Pose2(4.7, 0.0, 0.0), {5.0, 0.0}, p);
    EXPECT_EQ(near.request().kind, MarkerNavRequestKind::Look);
    MarkerNavigator far(map, Pose2(4.0, 0.0, 0.0), {5.0, 0.0}, p);
    EXPECT_EQ(far.request().kind, MarkerNavRequestKind::Walk);
    p.approach_average_m = 0.0;
    MarkerNavigator off(map, Pose2(4.7, 0.0, 0.0), {5.0, 0.0}, p);
    EXPECT_EQ(off.request().kind, MarkerNavRequestKind::Walk);
    EXPECT_NEAR(off.request().distance, 0.3, 1e-9);
}

// An averaged fix 0.08 m from the goal is within the 0.1 m tolerance, but the truth may not
// be: one more step toward the aim (0.05 m), then done; without the aim, done at once.
TEST(MarkerNavigation, AnAveragedFixWithinTheToleranceStepsToTheAim) {
    const GlobalMap map = corridorMap();
    const auto run = [&](double aim) {
        MarkerNavParams p;
        p.arrival_aim_m = aim;
        SimRobot robot;
        robot.truth = Pose2(4.92, 0.0, 0.0);
        MarkerNavigator nav(map, robot.truth, {5.0, 0.0}, p);
        std::vector<MarkerNavRequest> asked;
        for (int i = 0; i < 40; ++i) {
            const MarkerNavRequest r = nav.request();
            asked.push_back(r);
            if (r.kind == MarkerNavRequestKind::Done || r.kind == MarkerNavRequestKind::Failed)
                break;
            if (r.kind == MarkerNavRequestKind::Walk) {
                robot.move(r.turn, r.distance);
                nav.walkDone();
            } else {
                nav.lookResult(robot.look(r.head_yaw));
            }
        }
        return asked;
    };
    const auto walks = [](const std::vector<MarkerNavRequest>& asked) {
        std::vector<double> d;
        for (const auto& r : asked)
            if (r.kind == MarkerNavRequestKind::Walk)
                d.push_back(r.distance);
        return d;
    };
    const auto aimed = run(0.05);
    EXPECT_EQ(aimed.back().kind, MarkerNavRequestKind::Done);
    const std::vector<double> steps = walks(aimed);
    ASSERT_EQ(steps.size(), 1u);
    EXPECT_NEAR(steps[0], 0.08, 0.01);
    const auto plain = run(0.1);
    EXPECT_EQ(plain.back().kind, MarkerNavRequestKind::Done);
    EXPECT_TRUE(walks(plain).empty());
}

// Averaged fixes that scatter by stop (a code the map holds 0.14 m off, then another 0.14 m
// off the other way) make a robot that trusts each one walk back and forth past the goal;
// fused with the confirmation before, carried by the move, it settles.
TEST(MarkerNavigation, ConfirmationsAreFusedWithTheOneBefore) {
    const GlobalMap map = corridorMap();
    const Eigen::Vector2d goal(5.0, 0.0);
    const auto run = [&](bool fuse) {
        MarkerNavParams p;
        p.fuse_confirmations = fuse;
        p.max_moves = 30;
        SimRobot robot;
        robot.truth = Pose2(4.0, 0.0, 0.0);
        int stop = 0;
        const MarkerNavResult r = navigateMarkers(
            map, robot.truth, goal, p,
            [&](double yaw) {
                // Every image of one stop is off the same way; the next stop the other way.
                const Eigen::Vector2d off(stop % 2 == 0 ? 0.14 : -0.14, 0.0);
                SimRobot shifted = robot;
                shifted.truth = Pose2(robot.truth.t + off, robot.truth.theta);
                return shifted.look(yaw);
            },
            [&](double turn, double d) {
                robot.move(turn, d);
                ++stop;
            });
        return std::make_pair(r, (robot.truth.t - goal).norm());
    };
    const auto [fused, fusedError] = run(true);
    const auto [plain, plainError] = run(false);
    ASSERT_TRUE(fused.reached) << fused.failure;
    EXPECT_GT(fused.fused, 0);
    EXPECT_LE(fusedError, 0.1);
    EXPECT_EQ(plain.fused, 0);
    EXPECT_GT(plain.moves, fused.moves + 3) << "plain " << plain.moves << ", fused " << fused.moves;
    EXPECT_GT(plain.estimated_path_m, fused.estimated_path_m);
}

// A learning sweep pans once from right to left, and every direction the head can turn to is
// well inside two of its images (the 60.9 deg camera, 0.1 rad from either edge).
TEST(MarkerNavigation, ALearningSweepSeesEveryDirectionTwice) {
    const MarkerNavParams p;
    const std::vector<double> yaws = learningSweepYaws(p);
    EXPECT_TRUE(std::is_sorted(yaws.begin(), yaws.end()));
    EXPECT_EQ(yaws.size(), 2 * sweepYaws(p).size() - 1);
    for (double d = -p.head_yaw_range; d <= p.head_yaw_range; d += 0.01) {
        const auto n = std::count_if(yaws.begin(), yaws.end(),
                                     [&](double y) { return std::abs(y - d) <= kHfov / 2 - 0.1; });
        EXPECT_GE(n, 2) << "direction " << d;
    }
}

// After a move, the image and the recheck from the same place read every code's face as its
// mirror twin (the other solution of a small code's planar pose: near head-on, noise makes it
// win, and from one place it tends to win again). Both fixes agree, so the recheck alone
// accepts them: the estimate jumps by twice the view angle about the code. The twin that lies
// where the move should have ended is the fix instead.
TEST(MarkerNavigation, AFixReadAsItsMirrorTwinIsTurnedBack) {
    const GlobalMap map = corridorMap();
    SimRobot robot;
    robot.truth = Pose2(0.0, 0.0, 0.0);
    int moves = 0, mirrored = 0;
    const MarkerNavResult r = navigateMarkers(
        map, std::nullopt, {5.0, 0.0}, MarkerNavParams{},
        [&](double yaw) {
            auto seen = robot.look(yaw);
            if (moves == 3 && mirrored < 2) {
                ++mirrored;
                for (CodeInBody& c : seen)
                    c.pose.theta = mirroredFaceYaw(c.pose.t, c.pose.theta);
            }
            return seen;
        },
        [&](double turn, double d) {
            robot.move(turn, d);
            ++moves;
        });
    ASSERT_TRUE(r.reached) << r.failure;
    EXPECT_GE(mirrored, 1);
    EXPECT_EQ(r.rechecks, 0); // the twin was taken at once
    double worstJump = 0.0;
    for (size_t i = 1; i < r.estimates.size(); ++i)
        worstJump = std::max(worstJump, (r.estimates[i].pose.t - r.estimates[i - 1].pose.t).norm());
    EXPECT_LT(worstJump, 1.0);
    EXPECT_LT((robot.truth.t - Eigen::Vector2d(5.0, 0.0)).norm(), 0.1);
}
