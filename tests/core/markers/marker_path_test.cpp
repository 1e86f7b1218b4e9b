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
