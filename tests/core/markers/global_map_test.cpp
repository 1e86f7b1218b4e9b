#include "markers/global_map.hpp"
#include "markers/marker_map_edit.hpp"
#include "synthetic_marker_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace waymark;
using namespace waymark::testing;

namespace {

std::vector<LocalMap> corridorLocalMaps() {
    std::vector<LocalMap> maps;
    for (const auto& [name, pose] : corridorPoints())
        maps.push_back(localMapFromWorld(name, pose, corridorCodes()));
    return maps;
}

void expectPose(const Pose2& a, const Pose2& b, double tol = 1e-9) {
    EXPECT_NEAR((a.t - b.t).norm(), 0, tol)
        << a.x() << "," << a.y() << " vs " << b.x() << "," << b.y();
    EXPECT_NEAR(angleDiff(a.theta, b.theta), 0, tol);
}

bool hasLink(const GlobalMap& g, const std::string& a, const std::string& b) {
    return std::any_of(g.links.begin(), g.links.end(), [&](const auto& l) {
        return (l.first == a && l.second == b) || (l.first == b && l.second == a);
    });
}

} // namespace

// Noise-free local maps of a known world: one global map in the first point's frame, every
// point and code exactly where the world has it (relative to the first point).
TEST(GlobalMap, RecoversTheWorldFromNoiseFreeLocalMaps) {
    const auto maps = corridorLocalMaps();
    const auto globals = assembleGlobalMaps(maps);
    ASSERT_EQ(globals.size(), 1u);
    const GlobalMap& g = globals[0];
    const Pose2 origin = corridorPoints()[0].second;
    ASSERT_EQ(g.observation_points.size(), 6u);
    for (const auto& [name, pose] : corridorPoints())
        expectPose(g.observation_points.at(name), origin.inverse() * pose);
    ASSERT_EQ(g.codes.size(), corridorCodes().size());
    for (const auto& c : corridorCodes())
        expectPose(g.codes.at(c.label).pose, origin.inverse() * c.pose);
    EXPECT_EQ(g.joins.size(), 5u); // a spanning tree over 6 points
    EXPECT_TRUE(hasLink(g, "start", "P2"));
    EXPECT_TRUE(hasLink(g, "P4", "end"));
}

// Two local maps share A (near both points) and B (far); B is measured badly from the second
// point. The join goes through A, so the second point is placed exactly.
TEST(GlobalMap, JoinsThroughTheSharedCodeClosestToThePoints) {
    const std::vector<WorldCode> world = {{"A", Pose2(1.0, 1.0, -kPi / 2)},
                                          {"B", Pose2(1.0, -2.0, kPi / 2)}};
    const Pose2 p1(0, 0, 0), p2(2.0, 0.0, kPi / 2);
    LocalMap a = localMapFromWorld("one", p1, world, 5.0, 1.5);
    LocalMap b = localMapFromWorld("two", p2, world, 5.0, 1.5);
    ASSERT_EQ(a.codes.size(), 2u);
    ASSERT_EQ(b.codes.size(), 2u);
    for (auto& c : b.codes)
        if (c.label == "B")
            c.pose = Pose2(c.pose.t + Eigen::Vector2d(-0.3, 0.2), c.pose.theta + 0.2);
    const auto shared = closestSharedCode(a, b);
    ASSERT_TRUE(shared);
    EXPECT_EQ(shared->label, "A");
    // |A| from p1 = sqrt(2), from p2 = sqrt(2).
    EXPECT_NEAR(shared->distance_sum_m, 2 * std::sqrt(2.0), 1e-12);
    const auto g = assembleGlobalMaps({a, b}, GlobalMapMethod::SpanningTree);
    ASSERT_EQ(g.size(), 1u);
    expectPose(g[0].observation_points.at("two"), p2);
    ASSERT_EQ(g[0].joins.size(), 1u);
    EXPECT_EQ(g[0].joins[0].code, "A");
    // B is kept as the nearer point measured it: "one" (2.24 m; "two"'s bad estimate says
    // 2.59 m), so it is exact.
    expectPose(g[0].codes.at("B").pose, world[1].pose);
}

// Codes seen from two points: along the tree alone, the estimate of the nearer point is kept.
TEST(GlobalMap, KeepsTheNearestPointsEstimateOfACode) {
    const std::vector<WorldCode> world = {{"A", Pose2(1.0, 1.0, -kPi / 2)},
                                          {"C", Pose2(2.8, 1.0, -kPi / 2)}};
    LocalMap a = localMapFromWorld("one", Pose2(0, 0, 0), world, 5.0, 1.5);
    LocalMap b = localMapFromWorld("two", Pose2(2.5, 0, 0), world, 5.0, 1.5);
    for (auto& c : a.codes)
        if (c.label == "C")
            c.pose.t += Eigen::Vector2d(0.1, 0.0); // far from "one": a poor estimate
    const auto g = assembleGlobalMaps({a, b}, GlobalMapMethod::SpanningTree);
    ASSERT_EQ(g.size(), 1u);
    expectPose(g[0].codes.at("C").pose, world[1].pose);
}

TEST(GlobalMap, DisconnectedPartsGiveSeveralGlobalMaps) {
    const std::vector<WorldCode> kitchen = {{"K1", Pose2(1.0, 1.0, -kPi / 2)}};
    const std::vector<WorldCode> bedroom = {{"B1", Pose2(11.0, 1.0, -kPi / 2)}};
    std::vector<LocalMap> maps = {localMapFromWorld("k1", Pose2(0.5, 0, 0), kitchen),
                                  localMapFromWorld("b1", Pose2(10.5, 0, 0), bedroom),
                                  localMapFromWorld("k2", Pose2(1.5, 0, 0.5), kitchen),
                                  localMapFromWorld("b2", Pose2(11.5, 0, 0), bedroom)};
    const auto g = assembleGlobalMaps(maps);
    ASSERT_EQ(g.size(), 2u);
    EXPECT_EQ(g[0].id, 0);
    EXPECT_EQ(g[1].id, 1);
    EXPECT_EQ(g[0].observation_points.size(), 2u);
    EXPECT_TRUE(g[0].observation_points.count("k1") && g[0].observation_points.count("k2"));
    EXPECT_TRUE(g[1].observation_points.count("b1") && g[1].observation_points.count("b2"));
    // Each map is in the frame of its first local map.
    expectPose(g[1].observation_points.at("b1"), Pose2());
    expectPose(g[1].observation_points.at("b2"), Pose2(1.0, 0, 0));
}

TEST(GlobalMap, DuplicatePointNamesAreRefused) {
    LocalMap a, b;
    a.observation_point = b.observation_point = "P1";
    EXPECT_THROW(assembleGlobalMaps({a, b}), std::invalid_argument);
}

// The corridor in three parts: removing the local map that bridges two parts splits the global
// map; adding it back rejoins them.
TEST(MarkerMapEdit, RemovingTheBridgeSplitsAndAddingItBackRejoins) {
    const std::vector<WorldCode> world = {{"L", Pose2(1.0, 1.0, -kPi / 2)},
                                          {"R", Pose2(5.0, 1.0, -kPi / 2)}};
    MarkerMap map;
    addLocalMap(map, localMapFromWorld("left", Pose2(0.5, 0, 0), world));
    addLocalMap(map, localMapFromWorld("right", Pose2(5.5, 0, 0), world));
    EXPECT_EQ(map.global_maps.size(), 2u);
    const LocalMap bridge = localMapFromWorld("bridge", Pose2(3.0, 0, 0), world, 2.5, 1.2);
    ASSERT_EQ(bridge.codes.size(), 2u);
    addLocalMap(map, bridge);
    ASSERT_EQ(map.global_maps.size(), 1u);
    expectPose(map.global_maps[0].observation_points.at("right"), Pose2(5.0, 0, 0));
    EXPECT_TRUE(removeLocalMap(map, "bridge"));
    EXPECT_EQ(map.global_maps.size(), 2u);
    EXPECT_FALSE(removeLocalMap(map, "bridge"));
    addLocalMap(map, bridge);
    ASSERT_EQ(map.global_maps.size(), 1u);
    EXPECT_EQ(map.local_maps.size(), 3u);
    // Re-adding a point replaces its local map instead of duplicating it.
    addLocalMap(map, bridge);
    EXPECT_EQ(map.local_maps.size(), 3u);
}

// An annotation is stored with the nearest point and stays where it was put after rebuilds.
TEST(MarkerMapEdit, AnnotationsAreCarriedIntoTheGlobalMap) {
    MarkerMap map;
    for (const auto& l : corridorLocalMaps())
        addLocalMap(map, l);
    ASSERT_EQ(map.global_maps.size(), 1u);
    const Eigen::Vector2d at(3.3, 0.5);
    EXPECT_EQ(addAnnotation(map, 0, "walk slowly", at), "P4");
    EXPECT_EQ(addAnnotation(map, 7, "nowhere", at), "");
    removeLocalMap(map, "P2");
    addLocalMap(map, localMapFromWorld("P2", corridorPoints()[1].second, corridorCodes()));
    ASSERT_EQ(map.global_maps[0].annotations.size(), 1u);
    EXPECT_EQ(map.global_maps[0].annotations[0].text, "walk slowly");
    EXPECT_NEAR((map.global_maps[0].annotations[0].position - at).norm(), 0, 1e-9);
}

// A point past a door sees only the room beyond (automatic learning): its walked_pose, dead
// reckoning from the point it walked from, joins it when no code is shared, and the room's
// codes follow it.
TEST(GlobalMap, AWalkedPoseJoinsAPointThatSharesNoCode) {
    const std::vector<WorldCode> hall = {{"H1", Pose2(1.0, 1.0, -kPi / 2)}};
    const std::vector<WorldCode> room = {{"R1", Pose2(2.0, -2.0, kPi / 2)}};
    const Pose2 h(0.5, 0, 0), r(1.5, -1.0, -kPi / 2);
    LocalMap past = localMapFromWorld("r", r, room);
    past.walked_from = "h";
    past.walked_pose = h.inverse() * r;
    const auto g = assembleGlobalMaps({localMapFromWorld("h", h, hall), past});
    ASSERT_EQ(g.size(), 1u);
    expectPose(g[0].observation_points.at("r"), h.inverse() * r);
    expectPose(g[0].codes.at("R1").pose, h.inverse() * Pose2(2.0, -2.0, kPi / 2));
    ASSERT_EQ(g[0].joins.size(), 1u);
    EXPECT_TRUE(g[0].joins[0].walked);
    EXPECT_EQ(g[0].joins[0].code, "");
    EXPECT_FALSE(hasLink(g[0], "h", "r")); // no code seen from both
    // Without it the room is a map of its own.
    past.walked_pose.reset();
    EXPECT_EQ(assembleGlobalMaps({localMapFromWorld("h", h, hall), past}).size(), 2u);
}

// A shared code wins over a walked pose: dead reckoning drifts, the code does not.
TEST(GlobalMap, ASharedCodeIsPreferredToAWalkedPose) {
    const std::vector<WorldCode> codes = {{"C1", Pose2(1.0, 1.0, -kPi / 2)}};
    const Pose2 a(0.5, 0, 0), b(1.5, 0, 0.2);
    LocalMap second = localMapFromWorld("b", b, codes);
    second.walked_from = "a";
    second.walked_pose = Pose2(1.3, 0.2, 0.0); // 0.2 m and 0.2 rad off
    const auto g = assembleGlobalMaps({localMapFromWorld("a", a, codes), second});
    ASSERT_EQ(g.size(), 1u);
    ASSERT_EQ(g[0].joins.size(), 1u);
    EXPECT_FALSE(g[0].joins[0].walked);
    EXPECT_EQ(g[0].joins[0].code, "C1");
    // The adjustment weighs the walked pose against C1 seen from both: one code's face is as
    // uncertain as a walk's heading (0.04 rad), but a walk 5 sd off weighs a fifth (Cauchy), so
    // b ends within 0.05 m and 0.05 rad of the truth, the walk 0.2 off.
    expectPose(g[0].observation_points.at("b"), a.inverse() * b, 0.05);
}

// The closest shared code's face read 1.2 rad off from the second point (a misread: neither the
// face nor its mirror; positions are read to a centimetre, faces are not). The paper's tree joins
// through that face and turns the point by as much; the join through the shared codes' positions
// is exact; the least-squares map weighs the face that fits neither solution down (at full
// weight it leaves the point 1 cm and 0.009 rad off) and ends within millimetres.
TEST(GlobalMap, AFaceThatFitsNeitherSolutionWeighsLittle) {
    const std::vector<WorldCode> world = {{"A", Pose2(1.0, 1.0, -kPi / 2)},
                                          {"B", Pose2(0.2, 1.0, -kPi / 2)},
                                          {"C", Pose2(1.8, 1.0, -kPi / 2)},
                                          {"D", Pose2(1.0, -1.5, kPi / 2)}};
    const Pose2 p1(0, 0, 0), p2(2.0, 0.0, 0.3);
    LocalMap a = localMapFromWorld("one", p1, world, 5.0, 1.5);
    LocalMap b = localMapFromWorld("two", p2, world, 5.0, 1.5);
    ASSERT_EQ(a.codes.size(), 4u);
    ASSERT_EQ(b.codes.size(), 4u);
    for (auto& c : b.codes)
        if (c.label == "A")
            c.pose.theta += 1.2;
    ASSERT_EQ(closestSharedCode(a, b)->label, "A");
    const auto byPositions = joinThroughCodePositions(a, b, 0.5);
    ASSERT_TRUE(byPositions);
    expectPose(*byPositions, p2, 1e-9);
    EXPECT_FALSE(joinThroughCodePositions(a, b, 2.7)); // B and D, farthest apart: 2.62 m
    const auto tree = assembleGlobalMaps({a, b}, GlobalMapMethod::SpanningTree);
    EXPECT_NEAR(std::abs(angleDiff(tree[0].observation_points.at("two").theta, p2.theta)), 1.2,
                1e-9);
    const auto g = assembleGlobalMaps({a, b});
    ASSERT_EQ(g.size(), 1u);
    // The misread still pulls a little (Cauchy-weighted): millimetres.
    expectPose(g[0].observation_points.at("two"), p2, 5e-3);
    expectPose(g[0].codes.at("D").pose, world[3].pose, 5e-3);
}

// b shares one code with a, and reads its face 0.15 rad off (head-on from afar, where faces
// are read worst): joined through that face alone, b is turned by as much, and so is everything
// b sees. The walk from a to b (an automatic map's walked_pose, exact here) is weighed with
// the face by its own noise: a walk's heading is good to about 0.15 rad (a worn humanoid turns
// 0.1 rad off per move), a face seen head-on from 2.5 m to about 0.1, so the walk pulls b part
// of the way back.
TEST(GlobalMap, AWalkHoldsTheAngleOfAPointJoinedThroughOneCode) {
    const std::vector<WorldCode> codes = {{"C1", Pose2(1.0, 1.0, -kPi / 2)},
                                          {"R1", Pose2(3.5, -2.0, kPi / 2)}};
    const Pose2 a(0.5, 0, 0), b(1.5, 0, 0.2);
    const LocalMap first = localMapFromWorld("a", a, {codes[0]});
    LocalMap second = localMapFromWorld("b", b, codes, 3.0, 1.4);
    ASSERT_EQ(second.codes.size(), 2u);
    for (MappedCode& c : second.codes)
        if (c.label == "C1")
            c.pose.theta += 0.15;
    const auto turn = [&](const LocalMap& m) {
        const auto g = assembleGlobalMaps({first, m});
        return std::abs(
            angleDiff(g.at(0).observation_points.at("b").theta, (a.inverse() * b).theta));
    };
    EXPECT_NEAR(turn(second), 0.15, 1e-6); // the face alone
    second.walked_from = "a";
    second.walked_pose = a.inverse() * b;
    const double held = turn(second);
    EXPECT_LT(held, 0.135); // 0.126
    EXPECT_GT(held, 0.05);  // the walk is not trusted over the face
}
