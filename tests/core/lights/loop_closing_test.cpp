#include "lights/loop_closing.hpp"
#include "lights/synthetic_maps.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <random>
#include <set>

using namespace waymark;

namespace {

// A robot map of a walk over `corners` (closed polygons repeat the first corner), sampled every
// `step` metres, whose odometry heading drifts by `bias` rad per metre. A light is recorded at
// every corner, oriented along the outgoing side, labelled with the corner's name.
struct Synthetic {
    RobotMap map;
    std::vector<Eigen::Vector2d> truth; // true position of every row
};

Synthetic drivePolygon(const std::vector<Eigen::Vector2d>& corners, double bias, double step = 0.1,
                       const std::vector<std::string>& names = {}) {
    Synthetic s;
    Eigen::Vector2d odo = corners[0];
    double travelled = 0, t = 0;
    auto push = [&](const Eigen::Vector2d& truePos, double trueHeading) {
        s.map.trajectory.push_back({t, Pose2(odo, wrapAngle(trueHeading + bias * travelled))});
        s.truth.push_back(truePos);
        t += 0.25;
    };
    for (size_t c = 0; c + 1 < corners.size(); ++c) {
        const Eigen::Vector2d a = corners[c], b = corners[c + 1];
        const double heading = std::atan2((b - a).y(), (b - a).x());
        const int n = static_cast<int>(std::round((b - a).norm() / step));
        // The light at corner c, recorded at the first row of the side leaving it.
        push(a, heading);
        RobotMapLight l;
        l.id = "l" + std::to_string(s.map.lights.size() + 1);
        const size_t row = s.map.trajectory.size() - 1;
        l.index = row;
        const double odoHeading = s.map.trajectory[row].pose.theta;
        l.pose = Pose2(odo, wrapHalfTurn(odoHeading));
        if (!names.empty())
            l.crossing = names[c];
        s.map.lights.push_back(l);
        for (int i = 1; i <= n; ++i) {
            const Eigen::Vector2d d = (b - a) / n;
            odo += Eigen::Rotation2Dd(bias * travelled) * d;
            travelled += d.norm();
            push(a + d * i, heading);
        }
    }
    // The final corner's light (closing record).
    const size_t row = s.map.trajectory.size() - 1;
    RobotMapLight l;
    l.id = "l" + std::to_string(s.map.lights.size() + 1);
    l.index = row;
    const Eigen::Vector2d prev = corners[corners.size() - 2], last = corners.back();
    const double lastHeading = std::atan2((last - prev).y(), (last - prev).x());
    // Orientation of the light as a second pass would see it: along the first side.
    const Eigen::Vector2d first = corners[1] - corners[0];
    const double firstHeading = std::atan2(first.y(), first.x());
    l.pose =
        Pose2(odo, wrapHalfTurn(s.map.trajectory[row].pose.theta + (firstHeading - lastHeading)));
    if (!names.empty())
        l.crossing = names.back();
    s.map.lights.push_back(l);
    s.map.map_id = computeMapId(s.map);
    return s;
}

const std::vector<Eigen::Vector2d> kSquare = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}};

} // namespace

TEST(LoopClosing, SquareWithHeadingBiasClosesExactly) {
    // 0.01 rad/m over 40 m: the end heading is off by 0.4 rad and the loop gapes open.
    const Synthetic s = drivePolygon(kSquare, 0.01);
    const auto& lights = s.map.lights;
    ASSERT_GT((lights.back().pose.t - lights.front().pose.t).norm(), 2.5);
    const UserMap u = closeLoops(s.map, {{lights.front().id, lights.back().id}});
    ASSERT_EQ(u.cycles.size(), 1u);
    EXPECT_EQ(u.cycles[0].p, 0);
    EXPECT_NEAR(u.cycles[0].heading_change, -0.4, 1e-9);
    // Eq. 1 undoes a constant drift per metre exactly: the square comes back, eq. 2 has nothing
    // left to do.
    EXPECT_LT(u.cycles[0].offset_m, 1e-9);
    for (size_t i = 0; i < s.truth.size(); ++i)
        ASSERT_LT((u.trajectory[i].pose.t - s.truth[i]).norm(), 1e-9) << "row " << i;
    // The two records are one light now.
    EXPECT_EQ(u.lights.size(), lights.size() - 1);
    EXPECT_EQ(u.lights.front().instances.size(), 2u);
}

TEST(LoopClosing, LongDriftNeedsAHalfTurnCount) {
    // 0.04 rad/m over 40 m: the heading is off by 1.6 rad, more than the pi/2 the lights'
    // symmetry can tell apart, so theta_s - theta_e wraps and only p = -1 recovers the phase.
    const Synthetic s = drivePolygon(kSquare, 0.04);
    const auto& lights = s.map.lights;
    const UserMap u = closeLoops(s.map, {{lights.front().id, lights.back().id}});
    ASSERT_EQ(u.cycles.size(), 1u);
    EXPECT_EQ(u.cycles[0].p, -1);
    EXPECT_NEAR(u.cycles[0].heading_change, -1.6, 1e-9);
    for (size_t i = 0; i < s.truth.size(); ++i)
        ASSERT_LT((u.trajectory[i].pose.t - s.truth[i]).norm(), 1e-9) << "row " << i;
}

// --- Properties on synthetic corridor maps (synthetic_maps.hpp) ------------------------------

namespace {

namespace syn = waymark::synthetic;

// Expects the two records of every closed cycle to coincide after closing.
void expectCycleExtremitiesCoincide(const RobotMap& robot, const UserMap& user,
                                    const std::string& what) {
    for (const auto& c : user.cycles) {
        const Pose2 a = syn::correctedPose(robot, user, syn::indexOfRecord(robot, c.from));
        const Pose2 b = syn::correctedPose(robot, user, syn::indexOfRecord(robot, c.to));
        EXPECT_LT((a.t - b.t).norm(), 1e-6) << what << ": cycle " << c.from << " - " << c.to;
        EXPECT_LT(std::abs(halfTurnDiff(a.theta, b.theta)), 1e-6)
            << what << ": cycle " << c.from << " - " << c.to;
        EXPECT_EQ(user.lightOfInstance(c.from), user.lightOfInstance(c.to)) << what;
    }
}

// A random star-shaped polygon of 3..7 corners around the origin, 8..25 m from it.
syn::Corridors randomPolygon(std::mt19937& rng, int& corners) {
    std::uniform_int_distribution<int> count(3, 7);
    corners = count(rng);
    std::uniform_real_distribution<double> radius(8, 25), jitter(0.0, 1.0);
    std::vector<double> angles;
    const double gap = 2 * kPi / corners;
    for (int k = 0; k < corners; ++k)
        angles.push_back(k * gap + (0.15 + 0.7 * jitter(rng)) * gap);
    syn::Corridors c;
    for (int k = 0; k < corners; ++k) {
        const double r = radius(rng);
        c.node("P" + std::to_string(k), r * std::cos(angles[k]), r * std::sin(angles[k]));
    }
    for (int k = 0; k < corners; ++k)
        c.edge("P" + std::to_string(k), "P" + std::to_string((k + 1) % corners));
    return c;
}

std::vector<std::pair<size_t, size_t>> rowPairs(size_t from, size_t to, size_t stride) {
    std::vector<std::pair<size_t, size_t>> out;
    for (size_t i = from; i <= to; i += stride)
        for (size_t j = i + stride; j <= to; j += stride)
            out.push_back({i, j});
    return out;
}

} // namespace

TEST(LoopClosing, RandomDriftsCloseEveryCycleExactly) {
    std::mt19937 rng(20240611);
    std::uniform_real_distribution<double> bias(-0.03, 0.03), noise(0.0, 0.004), uniform(0, 1);
    for (int trial = 0; trial < 50; ++trial) {
        int corners = 0;
        const syn::Corridors c = randomPolygon(rng, corners);
        const int laps = uniform(rng) < 0.5 ? 1 : 2;
        std::vector<std::string> walk;
        for (int lap = 0; lap < laps; ++lap)
            for (int k = 0; k < corners; ++k)
                walk.push_back("P" + std::to_string(k));
        walk.push_back("P0");
        syn::DriveParams params;
        params.bias = bias(rng);
        params.heading_noise = noise(rng);
        params.distance_noise = noise(rng);
        params.seed = static_cast<unsigned>(trial + 1);
        params.crossings = {"P0"};
        const syn::Drive d = syn::drive(c, walk, params);
        const std::string what = "trial " + std::to_string(trial) + " (" + std::to_string(corners) +
                                 " corners, " + std::to_string(laps) + " laps, bias " +
                                 std::to_string(params.bias) + ")";
        const auto pairs = cyclesFromCrossings(d.map);
        ASSERT_EQ(pairs.size(), static_cast<size_t>(laps)) << what;
        UserMap u;
        ASSERT_NO_THROW(u = closeLoops(d.map, pairs)) << what;
        ASSERT_EQ(u.cycles.size(), pairs.size()) << what;
        expectCycleExtremitiesCoincide(d.map, u, what);
        // Every record of the start corner is one user light.
        const auto starts = syn::recordsOf(d.map, "N:P0");
        ASSERT_EQ(starts.size(), static_cast<size_t>(laps + 1)) << what;
        for (const auto& id : starts)
            EXPECT_EQ(u.lightOfInstance(id), u.lightOfInstance(starts.front())) << what;
    }
}

TEST(LoopClosing, LaterCycleMovesAnEnclosedClosedCycleOnlyRigidly) {
    // X -> A, a square A B C D A, then back to X the other way round: the cycle of X encloses
    // the cycle of A, which is closed first.
    syn::Corridors c;
    c.node("X", 0, -10), c.node("A", 0, 0), c.node("B", 10, 0), c.node("C", 10, 10);
    c.node("D", 0, 10), c.node("W", -10, 0), c.node("V", -10, -10);
    for (auto [a, b] : {std::pair{"X", "A"},
                        {"A", "B"},
                        {"B", "C"},
                        {"C", "D"},
                        {"D", "A"},
                        {"A", "W"},
                        {"W", "V"},
                        {"V", "X"}})
        c.edge(a, b);
    syn::DriveParams params;
    params.bias = 0.012;
    params.heading_noise = 0.002;
    params.crossings = {"A", "X"};
    const syn::Drive d = syn::drive(c, {"X", "A", "B", "C", "D", "A", "W", "V", "X"}, params);
    const auto pairs = cyclesFromCrossings(d.map);
    ASSERT_EQ(pairs.size(), 2u);
    const auto a = syn::recordsOf(d.map, "N:A");
    ASSERT_EQ(a.size(), 2u);
    ASSERT_EQ(pairs[0].first, a[0]);
    ASSERT_EQ(pairs[0].second, a[1]);

    const UserMap first = closeLoops(d.map, {pairs[0]});
    const UserMap both = closeLoops(d.map, pairs);
    ASSERT_EQ(both.cycles.size(), 2u);
    expectCycleExtremitiesCoincide(d.map, both, "enclosing");
    // The enclosing cycle really moved things: the end of the walk is not where closing only
    // the first cycle left it.
    ASSERT_GT((first.trajectory.back().pose.t - both.trajectory.back().pose.t).norm(), 0.5);

    const size_t s = d.map.findLight(a[0])->index, e = d.map.findLight(a[1])->index;
    for (const auto& [i, j] : rowPairs(s, e, 3)) {
        const double before = (first.trajectory[i].pose.t - first.trajectory[j].pose.t).norm();
        const double after = (both.trajectory[i].pose.t - both.trajectory[j].pose.t).norm();
        ASSERT_NEAR(before, after, 1e-9) << "rows " << i << ", " << j;
        const double turnBefore =
            angleDiff(first.trajectory[i].pose.theta, first.trajectory[j].pose.theta);
        const double turnAfter =
            angleDiff(both.trajectory[i].pose.theta, both.trajectory[j].pose.theta);
        ASSERT_NEAR(angleDiff(turnBefore, turnAfter), 0.0, 1e-9) << "rows " << i << ", " << j;
    }
}

TEST(LoopClosing, CycleClosedFirstAtTheStartOfALaterOneStaysInPlace) {
    // A figure eight through A: a square on the right, then one below-left. The pairs (A1, A2)
    // and (A1, A3) are given by hand; the second cycle starts with the first.
    syn::Corridors c;
    c.node("A", 0, 0), c.node("B", 10, 0), c.node("C", 10, 10), c.node("D", 0, 10);
    c.node("S", 0, -12), c.node("T", -12, -12), c.node("W", -12, 0);
    for (auto [x, y] : {std::pair{"A", "B"},
                        {"B", "C"},
                        {"C", "D"},
                        {"D", "A"},
                        {"A", "S"},
                        {"S", "T"},
                        {"T", "W"},
                        {"W", "A"}})
        c.edge(x, y);
    syn::DriveParams params;
    params.bias = -0.015;
    params.heading_noise = 0.002;
    params.distance_noise = 0.002;
    const syn::Drive d = syn::drive(c, {"A", "B", "C", "D", "A", "S", "T", "W", "A"}, params);
    const auto a = syn::recordsOf(d.map, "N:A");
    ASSERT_EQ(a.size(), 3u);

    const UserMap first = closeLoops(d.map, {{a[0], a[1]}});
    const UserMap both = closeLoops(d.map, {{a[0], a[1]}, {a[0], a[2]}});
    ASSERT_EQ(both.cycles.size(), 2u);
    expectCycleExtremitiesCoincide(d.map, both, "figure eight");
    ASSERT_GT((first.trajectory.back().pose.t - both.trajectory.back().pose.t).norm(), 0.5);
    const size_t e = d.map.findLight(a[1])->index;
    for (size_t i = 0; i <= e; ++i) {
        ASSERT_LT((first.trajectory[i].pose.t - both.trajectory[i].pose.t).norm(), 1e-9)
            << "row " << i;
        ASSERT_NEAR(angleDiff(first.trajectory[i].pose.theta, both.trajectory[i].pose.theta), 0.0,
                    1e-9)
            << "row " << i;
    }
    for (const auto& [i, j] : rowPairs(0, e, 4))
        ASSERT_NEAR((first.trajectory[i].pose.t - first.trajectory[j].pose.t).norm(),
                    (both.trajectory[i].pose.t - both.trajectory[j].pose.t).norm(), 1e-9);
    // The three records are one light.
    EXPECT_EQ(both.lightOfInstance(a[0])->instances.size(), 3u);
}

TEST(LoopClosing, OrderOfIndependentCyclesDoesNotMatter) {
    // Two squares joined by a corridor, each closed at its own corner.
    syn::Corridors c;
    c.node("A", 0, 0), c.node("B", 10, 0), c.node("C", 10, 10), c.node("D", 0, 10);
    c.node("E", 30, 0), c.node("F", 40, 0), c.node("G", 40, 12), c.node("H", 30, 12);
    for (auto [x, y] : {std::pair{"A", "B"},
                        {"B", "C"},
                        {"C", "D"},
                        {"D", "A"},
                        {"A", "E"},
                        {"E", "F"},
                        {"F", "G"},
                        {"G", "H"},
                        {"H", "E"}})
        c.edge(x, y);
    syn::DriveParams params;
    params.bias = 0.01;
    params.heading_noise = 0.003;
    params.distance_noise = 0.003;
    params.seed = 5;
    params.crossings = {"A", "E"};
    const syn::Drive d = syn::drive(c, {"A", "B", "C", "D", "A", "E", "F", "G", "H", "E"}, params);
    const auto pairs = cyclesFromCrossings(d.map);
    ASSERT_EQ(pairs.size(), 2u);
    const UserMap forwards = closeLoops(d.map, {pairs[0], pairs[1]});
    const UserMap backwards = closeLoops(d.map, {pairs[1], pairs[0]});
    EXPECT_EQ(userMapToJson(forwards).dump(), userMapToJson(backwards).dump());
    ASSERT_EQ(forwards.trajectory.size(), backwards.trajectory.size());
    for (size_t i = 0; i < forwards.trajectory.size(); ++i) {
        ASSERT_EQ(forwards.trajectory[i].pose.t, backwards.trajectory[i].pose.t) << "row " << i;
        ASSERT_EQ(forwards.trajectory[i].pose.theta, backwards.trajectory[i].pose.theta)
            << "row " << i;
    }
    // Closed in driven order whatever the order given.
    ASSERT_EQ(backwards.cycles.size(), 2u);
    EXPECT_EQ(backwards.cycles[0].from, pairs[0].first);
    EXPECT_EQ(backwards.cycles[1].from, pairs[1].first);
    expectCycleExtremitiesCoincide(d.map, forwards, "two squares");
}

namespace {

// Out and back along a 20 m dead end A - B with lights every 5 m.
syn::Drive deadEndWalk() {
    syn::Corridors c;
    c.node("A", 0, 0), c.node("B", 20, 0);
    c.edge("A", "B");
    syn::DriveParams params;
    params.bias = 0.01;
    params.heading_noise = 0.003;
    params.distance_noise = 0.003;
    params.seed = 11;
    params.crossings = {"A"};
    return syn::drive(c, {"A", "B", "A"}, params);
}

// Expects one user light per physical light, each holding only records of that light.
void expectOneUserLightPerPhysicalLight(const syn::Drive& d, const UserMap& u) {
    std::set<std::string> truths;
    for (const auto& l : d.map.lights)
        truths.insert(*l.truth);
    EXPECT_EQ(u.lights.size(), truths.size());
    std::set<std::string> seen;
    for (const auto& ul : u.lights) {
        ASSERT_FALSE(ul.instances.empty());
        const std::string truth = *d.map.findLight(ul.instances.front())->truth;
        EXPECT_TRUE(seen.insert(truth).second) << "two user lights for " << truth;
        for (const auto& i : ul.instances)
            EXPECT_EQ(*d.map.findLight(i)->truth, truth) << ul.id << " mixes " << i;
        EXPECT_EQ(ul.truth, truth);
    }
}

} // namespace

TEST(LoopClosing, DeadEndMergesDuplicatedLightsInReverseOrder) {
    const syn::Drive d = deadEndWalk();
    ASSERT_EQ(d.map.lights.size(), 9u); // A, 3 lights, B at the turn, 3 lights, A
    // Uncorrected, the way back has drifted away from the way out.
    ASSERT_GT((d.map.lights.front().pose.t - d.map.lights.back().pose.t).norm(), 0.5);
    const UserMap u = closeLoops(d.map, cyclesFromCrossings(d.map));
    ASSERT_EQ(u.cycles.size(), 1u);
    EXPECT_EQ(u.cycles[0].kind, CycleKind::DeadEnd);
    expectCycleExtremitiesCoincide(d.map, u, "dead end");
    expectOneUserLightPerPhysicalLight(d, u);
    EXPECT_EQ(u.lights.size(), 5u);
    // Interior records r1..r7: the way back passes them in reverse order.
    const auto& l = d.map.lights;
    for (size_t k = 1; k <= 3; ++k) {
        EXPECT_EQ(u.lightOfInstance(l[k].id), u.lightOfInstance(l[8 - k].id)) << l[k].id;
        EXPECT_EQ(u.lightOfInstance(l[k].id)->instances,
                  (std::vector<std::string>{l[k].id, l[8 - k].id}));
    }
    EXPECT_EQ(u.lightOfInstance(l[4].id)->instances, std::vector<std::string>{l[4].id});
}

TEST(LoopClosing, DeadEndSkipsALightMissedOnTheWayBack) {
    syn::Drive d = deadEndWalk();
    // The middle light is not seen on the way back.
    const auto middle = syn::recordsOf(d.map, "E:A-B:2");
    ASSERT_EQ(middle.size(), 2u);
    std::erase_if(d.map.lights, [&](const RobotMapLight& l) { return l.id == middle[1]; });
    d.map.map_id = computeMapId(d.map);
    const UserMap u = closeLoops(d.map, cyclesFromCrossings(d.map));
    ASSERT_EQ(u.cycles.size(), 1u);
    EXPECT_EQ(u.cycles[0].kind, CycleKind::DeadEnd);
    expectOneUserLightPerPhysicalLight(d, u);
    EXPECT_EQ(u.lightOfInstance(middle[0])->instances, std::vector<std::string>{middle[0]});
}

TEST(LoopClosing, SquareIsALoopNotADeadEnd) {
    syn::Corridors c;
    c.node("A", 0, 0), c.node("B", 10, 0), c.node("C", 10, 10), c.node("D", 0, 10);
    for (auto [x, y] : {std::pair{"A", "B"}, {"B", "C"}, {"C", "D"}, {"D", "A"}})
        c.edge(x, y);
    syn::DriveParams params;
    params.bias = 0.01;
    params.crossings = {"A"};
    const syn::Drive d = syn::drive(c, {"A", "B", "C", "D", "A"}, params);
    const UserMap u = closeLoops(d.map, cyclesFromCrossings(d.map));
    ASSERT_EQ(u.cycles.size(), 1u);
    EXPECT_EQ(u.cycles[0].kind, CycleKind::Loop);
    expectOneUserLightPerPhysicalLight(d, u);
}

TEST(LoopClosing, ManualPairClosesLikeACrossingLabelPair) {
    syn::Corridors c;
    c.node("A", 0, 0), c.node("B", 15, 0), c.node("C", 15, 10), c.node("D", 0, 10);
    for (auto [x, y] : {std::pair{"A", "B"}, {"B", "C"}, {"C", "D"}, {"D", "A"}})
        c.edge(x, y);
    syn::DriveParams params;
    params.bias = -0.02;
    params.heading_noise = 0.002;
    params.distance_noise = 0.002;
    params.seed = 3;
    params.crossings = {"A"};
    const syn::Drive labelled = syn::drive(c, {"A", "B", "C", "D", "A"}, params);
    params.crossings.clear();
    const syn::Drive plain = syn::drive(c, {"A", "B", "C", "D", "A"}, params);
    ASSERT_TRUE(cyclesFromCrossings(plain.map).empty());
    const auto a = syn::recordsOf(plain.map, "N:A");
    ASSERT_EQ(a.size(), 2u);

    const UserMap fromLabels = closeLoops(labelled.map, cyclesFromCrossings(labelled.map));
    for (const CyclePair& pair : {CyclePair{a[0], a[1]}, CyclePair{a[1], a[0]}}) {
        const UserMap manual = closeLoops(plain.map, {pair});
        // The maps differ only by their labels, hence by their ids.
        auto j1 = userMapToJson(fromLabels), j2 = userMapToJson(manual);
        EXPECT_EQ(j1["robot_map_id"], labelled.map.map_id);
        EXPECT_EQ(j2["robot_map_id"], plain.map.map_id);
        j1.erase("robot_map_id"), j2.erase("robot_map_id");
        EXPECT_EQ(j1.dump(), j2.dump()) << "pair " << pair.first << " - " << pair.second;
        ASSERT_EQ(manual.cycles.size(), 1u);
        EXPECT_EQ(manual.cycles[0].from, a[0]); // `from` is the record driven first
        EXPECT_EQ(manual.cycles[0].to, a[1]);
    }
}

TEST(LoopClosing, BadPairsAreRefusedWithTheirName) {
    const Synthetic s = drivePolygon(kSquare, 0.01);
    auto message = [&](const std::vector<CyclePair>& pairs) -> std::string {
        try {
            closeLoops(s.map, pairs);
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        return "(no std::invalid_argument)";
    };
    EXPECT_EQ(message({{"l1", "l99"}}), "cycle l1 - l99: unknown light l99");
    EXPECT_EQ(message({{"nope", "l5"}}), "cycle nope - l5: unknown light nope");
    EXPECT_EQ(message({{"l1", "l5"}, {"l2", ""}}), "cycle l2 - : unknown light ");
    EXPECT_EQ(message({{"l3", "l3"}}), "cycle l3 - l3: both ends are the same record");
}

TEST(LoopClosing, CyclesFromCrossingsPairsEachRevisitWithThePreviousRecord) {
    RobotMap map;
    for (int i = 0; i < 50; ++i)
        map.trajectory.push_back({i * 0.25, Pose2(i * 0.1, 0, 0)});
    auto light = [&](const std::string& id, size_t row, std::optional<std::string> crossing) {
        RobotMapLight l;
        l.id = id;
        l.index = row;
        l.pose = Pose2(row * 0.1, 0, 0);
        l.crossing = std::move(crossing);
        return l;
    };
    // Listed out of row order on purpose: pairing follows the rows.
    map.lights = {light("b2", 30, "B"),         light("a1", 0, "A"),  light("x1", 5, std::nullopt),
                  light("a3", 40, "A"),         light("b1", 10, "B"), light("a2", 20, "A"),
                  light("x2", 15, std::nullopt)};
    map.map_id = computeMapId(map);
    const auto pairs = cyclesFromCrossings(map);
    ASSERT_EQ(pairs.size(), 3u);
    EXPECT_EQ(pairs[0].first, "a1");
    EXPECT_EQ(pairs[0].second, "a2");
    EXPECT_EQ(pairs[1].first, "b1");
    EXPECT_EQ(pairs[1].second, "b2");
    EXPECT_EQ(pairs[2].first, "a2");
    EXPECT_EQ(pairs[2].second, "a3");
    // No labels, no cycles.
    for (auto& l : map.lights)
        l.crossing.reset();
    EXPECT_TRUE(cyclesFromCrossings(map).empty());
}

// Issue "lights at real-world odometry": a 60 m dead end driven out and back with the heading
// random walk of noise 0.02 (0.1 rad per sqrt metre). Eq. 1-2 leave the two legs metres apart,
// so pairing by position after closing (the old rule, 2 m) left duplicates; pairing by mirrored
// odometry distance from the turn finds every light.
TEST(LoopClosing, LongDeadEndAtHighHeadingNoiseLeavesNoDuplicate) {
    syn::Corridors c;
    c.node("A", 0, 0), c.node("B", 60, 0);
    c.edge("A", "B");
    int seedsWithFarLegs = 0;
    for (unsigned seed = 1; seed <= 6; ++seed) {
        syn::DriveParams params;
        params.heading_noise = 0.1;
        params.distance_noise = 0.002;
        params.seed = seed;
        params.crossings = {"A"};
        const syn::Drive d = syn::drive(c, {"A", "B", "A"}, params);
        const UserMap u = closeLoops(d.map, cyclesFromCrossings(d.map));
        ASSERT_EQ(u.cycles.size(), 1u);
        EXPECT_EQ(u.cycles[0].kind, CycleKind::DeadEnd) << "seed " << seed;
        SCOPED_TRACE("seed " + std::to_string(seed));
        expectOneUserLightPerPhysicalLight(d, u);
        // How far apart the legs were left: the case the old positional rule could not pair.
        double worst = 0;
        for (const auto& ul : u.lights)
            if (ul.instances.size() == 2) {
                const auto* a = d.map.findLight(ul.instances[0]);
                const auto* b = d.map.findLight(ul.instances[1]);
                const Pose2 pa = u.trajectory[a->index].pose *
                                 (d.map.trajectory[a->index].pose.inverse() * a->pose);
                const Pose2 pb = u.trajectory[b->index].pose *
                                 (d.map.trajectory[b->index].pose.inverse() * b->pose);
                worst = std::max(worst, (pa.t - pb.t).norm());
            }
        seedsWithFarLegs += worst > 2.0 ? 1 : 0;
    }
    EXPECT_GE(seedsWithFarLegs, 1) << "no seed separated the legs: the test proves nothing";
}

// A light seen on the way out only, in a long noisy dead end: its neighbours still pair.
TEST(LoopClosing, LongDeadEndSkipsALightSeenOneWayOnly) {
    syn::Corridors c;
    c.node("A", 0, 0), c.node("B", 40, 0);
    c.edge("A", "B");
    syn::DriveParams params;
    params.heading_noise = 0.08;
    params.seed = 3;
    params.crossings = {"A"};
    syn::Drive d = syn::drive(c, {"A", "B", "A"}, params);
    const auto third = syn::recordsOf(d.map, "E:A-B:3");
    ASSERT_EQ(third.size(), 2u);
    std::erase_if(d.map.lights, [&](const RobotMapLight& l) { return l.id == third[1]; });
    d.map.map_id = computeMapId(d.map);
    const UserMap u = closeLoops(d.map, cyclesFromCrossings(d.map));
    expectOneUserLightPerPhysicalLight(d, u);
}

TEST(LoopClosing, TwoCorridorsBetweenTheSameCrossingsStayApart) {
    // A square driven one and a half times with crossings labelled at A and C: the legs A-B-C
    // and C-D-A both join A and C, have the same length and turn alike (one left turn), but
    // leave A along different corridors. They must not be paired (failed before: every A-B
    // light was merged with a D-A light, 4 false merges per pass).
    syn::Corridors c;
    c.node("A", 0, 0), c.node("B", 20, 0), c.node("C", 20, 20), c.node("D", 0, 20);
    c.edge("A", "B"), c.edge("B", "C"), c.edge("C", "D"), c.edge("D", "A");
    for (unsigned seed = 1; seed <= 5; ++seed) {
        syn::DriveParams params;
        params.bias = 0.004;
        params.heading_noise = 0.02;
        params.seed = seed;
        params.crossings = {"A", "C"};
        const syn::Drive d = syn::drive(c, {"A", "B", "C", "D", "A", "B", "C"}, params);
        const UserMap u = closeLoops(d.map, cyclesFromCrossings(d.map));
        for (const auto& l : u.lights)
            for (const auto& id : l.instances)
                EXPECT_EQ(d.map.findLight(id)->truth, d.map.findLight(l.instances[0])->truth)
                    << "seed " << seed << ": " << l.id << " holds " << id;
        // The corridor driven twice (A-B-C) is still merged: 16 physical lights, one each.
        EXPECT_EQ(u.lights.size(), 16u) << "seed " << seed;
    }
}

// A corridor A-B with two spurs of different lengths at B (B-C 32 m, B-D 12 m), driven
// A, B, C, B, D, B, A: the outer cycle A..A is out and back and holds the two spur cycles.
// Mirroring arc lengths over the whole outer cycle paired the way out to C with the way back
// from D (same distance from the turn of the outer cycle): every second B-C light was merged
// with a B-D light, two user lights for fifteen. The spurs must be set aside first.
TEST(LoopClosing, ADeadEndHoldingTwoUnequalSpursPairsOnlyItsOwnLegs) {
    syn::Corridors c;
    c.spacing = 4.0;
    c.node("A", 0, 0), c.node("B", 30, 0), c.node("C", 62, 0), c.node("D", 30, 12);
    c.edge("A", "B"), c.edge("B", "C"), c.edge("B", "D");
    for (double bias : {0.0, 0.004}) {
        SCOPED_TRACE("bias " + std::to_string(bias));
        syn::DriveParams params;
        params.bias = bias;
        params.crossings = {"A", "B", "C", "D"};
        const syn::Drive d = syn::drive(c, {"A", "B", "C", "B", "D", "B", "A"}, params);
        const UserMap u = closeLoops(d.map, cyclesFromCrossings(d.map));
        ASSERT_EQ(u.cycles.size(), 3u);
        for (const auto& cycle : u.cycles)
            EXPECT_EQ(cycle.kind, CycleKind::DeadEnd) << cycle.from << " - " << cycle.to;
        expectOneUserLightPerPhysicalLight(d, u);
    }
}

TEST(LoopClosing, APhaseIsSoughtOverTheWholeCycleNotItsFreePartOnly) {
    // A 20 m square whose first three sides (60 m) an earlier cycle closed and locked; the
    // fourth side, driven afresh, drifted 0.095 rad/m: 1.9 rad at the end. The tubes' symmetry
    // shows -1.24 rad (1.9 - pi), so only p = -1 undoes it. Bounded by the free 20 m
    // (min(0.05 * 20, 0.3 * sqrt(20)) = 1.0 rad) p = -1 was not tried and eq. 2 had
    // 24 m left to stretch away; over the whole 80 m cycle the bound is min(4.0, 0.3 * sqrt(80))
    // = 2.68 rad.
    std::vector<Eigen::Vector2d> points, truth;
    std::vector<double> heading;
    std::vector<char> locked;
    const std::vector<Eigen::Vector2d> corners = {{0, 0}, {20, 0}, {20, 20}, {0, 20}};
    for (size_t c = 0; c < 3; ++c)
        for (int i = 0; i < 200; ++i) {
            const Eigen::Vector2d d = (corners[c + 1] - corners[c]) / 200.0;
            points.push_back(corners[c] + i * d);
            heading.push_back(std::atan2(d.y(), d.x()));
            locked.push_back(1);
        }
    const double bias = 0.095;
    Eigen::Vector2d odo = corners[3];
    for (int i = 0; i <= 200; ++i) {
        const double drift = bias * 0.1 * i;
        truth.push_back(corners[3] + Eigen::Vector2d(0, -0.1 * i));
        points.push_back(odo);
        heading.push_back(-kPi / 2 + drift);
        locked.push_back(i == 0 ? 1 : 0);
        odo += Eigen::Rotation2Dd(drift) * Eigen::Vector2d(0, -0.1);
    }
    const size_t e = points.size() - 1, s = 0;
    ASSERT_GT(points[e].norm(), 10.0); // the drift left the square wide open
    // The start's tube lies along the first side; the end sees it turned by the drift.
    const ChainInput in{&points, &heading, &locked, s, e, 0.0, wrapHalfTurn(bias * 20.0)};
    const auto closure = closeChain(in, 4, [](double) { return Eigen::Vector2d(0, 0); });
    ASSERT_TRUE(closure);
    EXPECT_EQ(closure->p, -1);
    EXPECT_NEAR(closure->rotation, -1.9, 1e-9);
    EXPECT_LT(closure->offset, 0.05);
    for (size_t i = 0; i < truth.size(); ++i)
        ASSERT_LT((points[600 + i] - truth[i]).norm(), 0.05) << "row " << 600 + i;
}

TEST(LoopClosing, ALoopHoldingASpurHalfwayRoundIsNoDeadEnd) {
    // A loop A-B-C-D with a spur C-F driven out and back on the way: the robot turns round at
    // F, halfway along the loop's arc, and the crossings it labels read C, C, the same
    // backwards. Seen whole, the loop looked out and back: its way out was paired with its way
    // back (10 false merges, 6.2 m rms, "no mapped light near node D"). With the spur set
    // aside it turns a quarter (tee) or a third (zigzag, 120 degrees) at C, no half turn.
    struct Shape {
        const char* name;
        Eigen::Vector2d b, c, d, f;
    };
    const Shape shapes[] = {{"tee", {36, 0}, {36, 18}, {0, 18}, {36, 40}},
                            {"zigzag", {20, 0}, {30, 17}, {10, 17}, {49.7, 17}}};
    for (const Shape& shape : shapes)
        for (double bias : {0.0, 0.004}) {
            SCOPED_TRACE(std::string(shape.name) + ", bias " + std::to_string(bias));
            syn::Corridors c;
            c.spacing = 4.5;
            c.node("A", 0, 0), c.node("B", shape.b.x(), shape.b.y());
            c.node("C", shape.c.x(), shape.c.y()), c.node("D", shape.d.x(), shape.d.y());
            c.node("F", shape.f.x(), shape.f.y());
            c.edge("A", "B"), c.edge("B", "C"), c.edge("C", "D"), c.edge("D", "A");
            c.edge("C", "F");
            syn::DriveParams params;
            params.bias = bias;
            params.crossings = {"A", "C"};
            const syn::Drive d = syn::drive(c, {"A", "B", "C", "F", "C", "D", "A"}, params);
            const UserMap u = closeLoops(d.map, cyclesFromCrossings(d.map));
            ASSERT_EQ(u.cycles.size(), 2u);
            EXPECT_EQ(u.cycles[0].kind, CycleKind::DeadEnd); // C .. C, the spur
            EXPECT_EQ(u.cycles[1].kind, CycleKind::Loop);    // A .. A
            expectOneUserLightPerPhysicalLight(d, u);
        }
}

TEST(LoopClosing, ALegDrivenThreeTimesPairsWholeBetweenItsCrossings) {
    // Three blocks in a row: A-B out, round the first block back to A, A-B again, round the
    // second block back to B, then B-A home. The last cycle (A .. A) is out and back along
    // A-B, and its mirror pairing makes the second and third passes' lights seen twice; as
    // anchors they cut those passes into pieces with nothing between their ends, so the
    // first pass found no leg to pair with and its lights stayed apart where the drift had
    // left them over a metre off. Heading noise 0.075 rad/sqrt(m), what 1.5 % gives the
    // simulated base: 5 lights left twice over these 12 seeds before.
    syn::Corridors c;
    c.node("A", 0, 0), c.node("B", 25, 0), c.node("C", 25, 20), c.node("D", 0, 20);
    c.node("E", 50, 0), c.node("F", 50, 20);
    c.edge("A", "B"), c.edge("B", "C"), c.edge("C", "D"), c.edge("D", "A");
    c.edge("B", "E"), c.edge("E", "F"), c.edge("F", "C");
    int left = 0;
    for (unsigned seed = 1; seed <= 12; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        syn::DriveParams params;
        params.heading_noise = 0.075;
        params.seed = seed;
        params.crossings = {"A", "B", "C"};
        const syn::Drive d =
            syn::drive(c, {"A", "B", "C", "D", "A", "B", "E", "F", "C", "B", "A"}, params);
        const UserMap u = closeLoops(d.map, cyclesFromCrossings(d.map));
        std::map<std::string, int> perLight;
        for (const auto& l : u.lights) {
            std::set<std::string> truths;
            for (const auto& id : l.instances)
                truths.insert(*d.map.lights[syn::indexOfRecord(d.map, id)].truth);
            EXPECT_EQ(truths.size(), 1u) << l.id << " merges two lights";
            for (const auto& t : truths)
                left += perLight[t]++ > 0;
        }
    }
    EXPECT_EQ(left, 0) << "duplicate lights left over 12 seeds";
}
