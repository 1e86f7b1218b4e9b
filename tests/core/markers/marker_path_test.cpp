#include "markers/marker_path.hpp"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

// Hand-made graph:   D(1,1) --- E(2,1)
//                    |             |
//  A(0,0) --- B(1,0) --- C(3,0)    |        F(9,9) alone
//                           \______/
GlobalMap handGraph() {
    GlobalMap g;
    g.observation_points = {{"A", Pose2(0, 0, 0)}, {"B", Pose2(1, 0, 0)}, {"C", Pose2(3, 0, 0)},
                            {"D", Pose2(1, 1, 0)}, {"E", Pose2(2, 1, 0)}, {"F", Pose2(9, 9, 0)}};
    g.links = {{"A", "B"}, {"B", "C"}, {"B", "D"}, {"D", "E"}, {"E", "C"}};
    return g;
}

} // namespace

TEST(MarkerPath, ClosestObservationPoint) {
    const GlobalMap g = handGraph();
    EXPECT_EQ(*closestObservationPoint(g, {0.4, 0.1}), "A");
    EXPECT_EQ(*closestObservationPoint(g, {1.6, 1.2}), "E");
    EXPECT_FALSE(closestObservationPoint(GlobalMap{}, {0, 0}));
}

TEST(MarkerPath, ShortestPathOnAHandMadeGraph) {
    const GlobalMap g = handGraph();
    // A-B-C is 3; A-B-D-E-C is 1 + 1 + 1 + sqrt(2).
    EXPECT_EQ(shortestObservationPath(g, "A", "C"), (std::vector<std::string>{"A", "B", "C"}));
    EXPECT_EQ(shortestObservationPath(g, "A", "E"), (std::vector<std::string>{"A", "B", "D", "E"}));
    EXPECT_EQ(shortestObservationPath(g, "C", "C"), (std::vector<std::string>{"C"}));
    EXPECT_TRUE(shortestObservationPath(g, "A", "F").empty());
    EXPECT_TRUE(shortestObservationPath(g, "A", "nowhere").empty());
}

// Robot just past p_i, facing on: going back to p_i is a half turn (a1 = pi, a2 = pi, b3 = 0:
// 2 pi > pi/2) -> use p_{i+1}.
TEST(MarkerPath, TurnaroundWhenTheWaypointIsBehind) {
    EXPECT_TRUE(causesTurnaround(Pose2(0.5, 0, 0), {0, 0}, {1.5, 0}));
}

// p_i ahead, p_{i+1} ahead-left: a1 = 0, a2 = pi/4, b3 = atan(1/2); pi/4 < 0.46 + pi/2 -> p_i.
TEST(MarkerPath, NoTurnaroundWhenTheWaypointIsAhead) {
    EXPECT_FALSE(causesTurnaround(Pose2(0, 0, 0), {1, 0}, {2, 1}));
}

// Side cases: p_i to the left (a1 = pi/2). Then right toward p_{i+1} ahead of the robot
// (a2 = -pi/2, b3 = pi/4): pi > 3 pi/4 -> skip. Then on to the upper left (a2 = pi/4,
// b3 = atan2(2, -1) = 2.03): 2.36 < 3.61 -> keep.
TEST(MarkerPath, TurnaroundSideCases) {
    EXPECT_TRUE(causesTurnaround(Pose2(0, 0, 0), {0, 1}, {1, 1}));
    EXPECT_FALSE(causesTurnaround(Pose2(0, 0, 0), {0, 1}, {-1, 2}));
    // Heading matters: the same points facing +y make p_i straight ahead.
    EXPECT_FALSE(causesTurnaround(Pose2(0, 0, kPi / 2), {0, 1}, {1, 1}));
}

TEST(MarkerPath, PlanTargetsTheFirstWaypointThenSkipsOnTurnaround) {
    const GlobalMap g = handGraph();
    // At the start facing B: p_1 = A is behind... but A is 0.1 m away: reached, so B.
    auto plan = planMarkerPath(g, Pose2(0.1, 0, 0), {3.0, 0.2}, 0.25);
    ASSERT_TRUE(plan);
    EXPECT_EQ(plan->path, (std::vector<std::string>{"A", "B", "C"}));
    EXPECT_EQ(*plan->target_point, "B");
    EXPECT_FALSE(plan->turnaround_skip);
    // Past B (nearest) toward C: heading back to B would be a turnaround -> C.
    plan = planMarkerPath(g, Pose2(1.6, 0, 0), {3.0, 0.2}, 0.25);
    ASSERT_TRUE(plan);
    EXPECT_EQ(plan->path.front(), "B");
    EXPECT_EQ(*plan->target_point, "C");
    EXPECT_TRUE(plan->turnaround_skip);
    // Same place, facing back toward B: no turnaround, B it is.
    plan = planMarkerPath(g, Pose2(1.6, 0, kPi), {3.0, 0.2}, 0.25);
    EXPECT_EQ(*plan->target_point, "B");
    // Near the last point: the destination itself.
    plan = planMarkerPath(g, Pose2(2.9, 0, 0), {3.0, 0.2}, 0.25);
    EXPECT_FALSE(plan->target_point);
    EXPECT_NEAR((plan->target - Eigen::Vector2d(3.0, 0.2)).norm(), 0, 1e-12);
    // Disconnected: no plan.
    EXPECT_FALSE(planMarkerPath(g, Pose2(0, 0, 0), {9, 9.5}, 0.25));
}

// Walked passages zigzag as the exploration did: from P7, the nearest point, the way on first
// walks back through P8 and P9 to P10, which is only 0.08 m farther from the robot. The paper's
// rule (slack 0) targets P7; at the next fix, nearer P10, the plan targets P10, then P7 again:
// two-rooms-auto's robots walked to and fro so for 200 moves. With a slack, P10 from here.
TEST(MarkerPath, TheFirstPointIsTheOneWithTheShortestWayOn) {
    GlobalMap g;
    g.observation_points = {{"P7", Pose2(0.3, 0.0, 0.0)},
                            {"P8", Pose2(0.3, -1.0, 0.0)},
                            {"P9", Pose2(1.0, -1.5, 0.0)},
                            {"P10", Pose2(1.5, 0.0, 0.0)},
                            {"P12", Pose2(3.0, 0.0, 0.0)}};
    g.passages = {{"P7", "P8"}, {"P8", "P9"}, {"P9", "P10"}, {"P10", "P12"}};
    const Pose2 robot(0.85, 0.5, 0.0);
    const Eigen::Vector2d goal(3.2, 0.0);
    const auto paper = planMarkerPath(g, robot, goal, 0.25);
    ASSERT_TRUE(paper);
    EXPECT_EQ(paper->path, (std::vector<std::string>{"P7", "P8", "P9", "P10", "P12"}));
    const auto slack = planMarkerPath(g, robot, goal, 0.25, 0.5);
    ASSERT_TRUE(slack);
    EXPECT_EQ(slack->path, (std::vector<std::string>{"P10", "P12"}));
    EXPECT_EQ(*slack->target_point, "P10");
    // Beyond the slack the nearest point is kept.
    EXPECT_EQ(planMarkerPath(g, robot, goal, 0.25, 0.05)->path.front(), "P7");
}
