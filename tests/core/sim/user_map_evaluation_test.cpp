#include "eval/user_map_evaluation.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <random>

using namespace waymark;

namespace {

// A world of scattered lights L1..Ln.
World scatteredWorld(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coord(-40, 40), angle(-1.5, 1.5);
    World w;
    w.name = "scattered";
    for (int i = 1; i <= n; ++i)
        w.lights.push_back(
            {"L" + std::to_string(i), coord(rng), coord(rng), angle(rng), 1.2, 0.15});
    return w;
}

// The user map that has each world light once, moved by the similarity (scale, rotation, shift).
UserMap similarCopy(const World& w, double scale, double rotation, const Eigen::Vector2d& shift) {
    UserMap u;
    const Eigen::Rotation2Dd r(rotation);
    int k = 0;
    for (const auto& l : w.lights) {
        UserLight ul;
        ul.id = "u" + std::to_string(++k);
        ul.pose = Pose2(shift + scale * (r * Eigen::Vector2d(l.x, l.y)),
                        wrapHalfTurn(l.theta + rotation));
        ul.instances = {"l" + std::to_string(k)};
        ul.truth = l.id;
        u.lights.push_back(ul);
    }
    return u;
}

} // namespace

TEST(UserMapEvaluation, SimilarCopyOfTheWorldHasNoError) {
    const World w = scatteredWorld(30, 1);
    for (const auto& [scale, rotation, shift] : {std::tuple{1.0, 0.0, Eigen::Vector2d(0, 0)},
                                                 std::tuple{0.93, 0.7, Eigen::Vector2d(12, -5)},
                                                 std::tuple{1.2, -2.9, Eigen::Vector2d(-300, 1000)},
                                                 std::tuple{0.01, 3.1, Eigen::Vector2d(1, 1)}}) {
        const UserMapFigures f = evaluateUserMap(similarCopy(w, scale, rotation, shift), w, 12.5);
        EXPECT_EQ(f.lights, 30);
        EXPECT_EQ(f.duplicate_lights_left, 0);
        EXPECT_NEAR(f.rms_error_m, 0.0, 1e-9) << "scale " << scale << ", rotation " << rotation;
        EXPECT_EQ(f.time_ms, 12.5);
    }
}

TEST(UserMapEvaluation, ErrorIsInWorldMetresWhateverTheMapScale) {
    const World w = scatteredWorld(20, 2);
    UserMap u = similarCopy(w, 1.0, 0.0, {0, 0});
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0, 0.3);
    for (auto& l : u.lights)
        l.pose.t += Eigen::Vector2d(noise(rng), noise(rng));
    const double rms = evaluateUserMap(u, w, 0).rms_error_m;
    EXPECT_GT(rms, 0.1);
    EXPECT_LT(rms, 0.6);
    // The same noisy map, scaled, rotated and shifted: the error is measured after alignment.
    UserMap moved = u;
    const Eigen::Rotation2Dd r(1.1);
    for (auto& l : moved.lights)
        l.pose.t = Eigen::Vector2d(5, 7) + 2.5 * (r * l.pose.t);
    EXPECT_NEAR(evaluateUserMap(moved, w, 0).rms_error_m, rms, 1e-9);
}

TEST(UserMapEvaluation, CountsDuplicatesAndCycles) {
    const World w = scatteredWorld(10, 4);
    UserMap u = similarCopy(w, 1.0, 0.3, {1, 2});
    // L3 mapped three times, L7 twice: three user lights too many.
    for (const auto& [truth, copies] : {std::pair{"L3", 2}, std::pair{"L7", 1}})
        for (int i = 0; i < copies; ++i) {
            UserLight extra =
                *std::find_if(u.lights.begin(), u.lights.end(),
                              [&t = truth](const UserLight& l) { return l.truth == t; });
            extra.id += "-copy" + std::to_string(i);
            extra.instances = {extra.id};
            u.lights.push_back(extra);
        }
    // A light matching no world light, and one without truth, are no duplicates.
    u.lights.push_back({"ghost", Pose2(0, 0, 0), {"lg"}, std::string("L99")});
    u.lights.push_back({"plain", Pose2(0, 0, 0), {"lp"}, std::nullopt});
    u.cycles = {{"l1", "l2", CycleKind::Loop, 0, 0.1, 0.5},
                {"l3", "l4", CycleKind::DeadEnd, 0, 0, 0},
                {"l5", "l6", CycleKind::DeadEnd, 1, 3.0, 0.2}};
    const UserMapFigures f = evaluateUserMap(u, w, 0);
    EXPECT_EQ(f.lights, 15);
    EXPECT_EQ(f.duplicate_lights_left, 3);
    EXPECT_EQ(f.cycles_closed, 3);
    EXPECT_EQ(f.dead_ends, 2);
    // Exact copies of mapped lights do not add error.
    EXPECT_NEAR(f.rms_error_m, 0.0, 1e-9);

    const auto j = toJson(f);
    EXPECT_EQ(j["lights"], 15);
    EXPECT_EQ(j["duplicate_lights_left"], 3);
    EXPECT_EQ(j["cycles_closed"], 3);
    EXPECT_EQ(j["dead_ends"], 2);
    EXPECT_TRUE(j.contains("rms_error_m"));
    EXPECT_TRUE(j.contains("time_ms"));
}

TEST(UserMapEvaluation, FewerThanTwoMatchedLightsHaveNoError) {
    const World w = scatteredWorld(3, 5);
    UserMap u = similarCopy(w, 1.0, 0.0, {0, 0});
    u.lights.resize(1);
    u.lights[0].pose.t += Eigen::Vector2d(3, 3);
    EXPECT_EQ(evaluateUserMap(u, w, 0).rms_error_m, 0.0);
    EXPECT_EQ(evaluateUserMap(UserMap{}, w, 0).lights, 0);
}

// Issue "lights at real-world odometry", grid at 2 % noise: a corridor merged with the right
// records but a half turn off made the jump at its crossing turn the robot round (53 m off).
// The evaluation names such merges. Hand-worked: a robot passes light L1 at row 0 heading east
// and at row 2 heading west; its odometry believes it heads east both times (a half turn of
// drift). A user map that keeps odometry's headings (correction 0 at both rows) merged the two
// records a half turn wrong; one that turns row 2 by pi got it right.
TEST(UserMapEvaluation, NamesRecordsMergedAtTheWrongHalfTurn) {
    World w;
    w.lights.push_back({"L1", 0.0, 0.0, 0.0, 1.2, 0.15});
    RobotMap robot;
    for (int i = 0; i < 3; ++i)
        robot.trajectory.push_back({i * 1.0, Pose2(0.0, 0.0, 0.0)});
    robot.lights.push_back({"l1", Pose2(0, 0, 0), 0, std::nullopt, std::string("L1")});
    robot.lights.push_back({"l2", Pose2(0, 0, 0), 2, std::nullopt, std::string("L1")});
    const std::vector<Pose2> truth{Pose2(0, 0, 0), Pose2(0, 0, kPi / 2), Pose2(0, 0, kPi)};
    UserMap u;
    u.trajectory = robot.trajectory;
    UserLight l;
    l.id = "u1";
    l.instances = {"l1", "l2"};
    l.truth = "L1";
    u.lights.push_back(l);

    const UserMapFigures wrong = evaluateUserMap(u, w, 0, &robot, &truth);
    EXPECT_EQ(wrong.wrong_half_turns, 1);
    ASSERT_EQ(wrong.merges.size(), 1u);
    EXPECT_EQ(wrong.merges[0]["wrong_half_turn"], nlohmann::ordered_json::array({"l2"}));
    EXPECT_EQ(toJson(wrong)["wrong_half_turns"], 1);

    u.trajectory[2].pose.theta = kPi - 0.2; // turned round, within a quarter turn of the truth
    const UserMapFigures right = evaluateUserMap(u, w, 0, &robot, &truth);
    EXPECT_EQ(right.wrong_half_turns, 0);
    EXPECT_FALSE(right.merges[0].contains("wrong_half_turn"));
    // Without the true rows nothing is claimed.
    EXPECT_EQ(evaluateUserMap(u, w, 0, &robot).wrong_half_turns, 0);
}
