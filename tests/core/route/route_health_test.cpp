#include "route/route_health.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

using namespace waymark;

namespace {

// A robot map holding only light records "l0", "l1", ... at the given positions.
RobotMap mapWithLights(const std::vector<Eigen::Vector2d>& positions) {
    RobotMap map;
    map.map_id = "test";
    for (size_t i = 0; i < positions.size(); ++i) {
        RobotMapLight l;
        l.id = "l" + std::to_string(i);
        l.pose = Pose2(positions[i], 0.0);
        map.lights.push_back(l);
    }
    return map;
}

Mission missionOf(std::vector<MissionStep> steps) {
    Mission m;
    m.map_id = "test";
    m.steps = std::move(steps);
    return m;
}

SegmentStep segment(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                    std::vector<std::string> lights = {}) {
    return SegmentStep{from, to, std::nullopt, std::move(lights)};
}

} // namespace

TEST(RouteHealth, StraightSegmentPassesItsLightsAndFindsTheLongestStretch) {
    // 20 m along x, lights at 2, 5 and 18 m (a little off the line): stretches 2, 3, 13, 2.
    const RobotMap map = mapWithLights({{2, 0.1}, {5, -0.2}, {18, 0.5}});
    const RouteHealth h = checkRouteHealth(missionOf({segment({0, 0}, {20, 0})}), map);
    ASSERT_EQ(h.segments.size(), 1u);
    const SegmentHealth& s = h.segments[0];
    EXPECT_EQ(s.segment, 0u);
    EXPECT_EQ(s.step, 0u);
    EXPECT_DOUBLE_EQ(s.length, 20.0);
    EXPECT_EQ(s.lights_passed, 3);
    EXPECT_DOUBLE_EQ(s.longest_gap, 13.0);
    EXPECT_TRUE(s.warning);
    EXPECT_DOUBLE_EQ(h.max_gap, 13.0);
    EXPECT_DOUBLE_EQ(h.gap_limit, 10.0);
    EXPECT_EQ(h.warnings(), 1);

    // The same lights under a limit of 15 m: no warning.
    const RouteHealth relaxed =
        checkRouteHealth(missionOf({segment({0, 0}, {20, 0})}), map, {1.0, 15.0});
    EXPECT_FALSE(relaxed.segments[0].warning);
    EXPECT_EQ(relaxed.warnings(), 0);
}

TEST(RouteHealth, ALightFarFromTheLineIsNotPassed) {
    // The light at 5 m lies 3 m beside the line: not passed, so the stretch is 2 -> 18.
    const RobotMap map = mapWithLights({{2, 0}, {5, 3.0}, {18, 0}});
    const Mission m = missionOf({segment({0, 0}, {20, 0})});
    const RouteHealth h = checkRouteHealth(m, map);
    EXPECT_EQ(h.segments[0].lights_passed, 2);
    EXPECT_DOUBLE_EQ(h.segments[0].longest_gap, 16.0);
    EXPECT_TRUE(h.segments[0].warning);
    // A corridor wider than 3 m takes it in.
    const RouteHealth wide = checkRouteHealth(m, map, {3.5, 10.0});
    EXPECT_EQ(wide.segments[0].lights_passed, 3);
    EXPECT_DOUBLE_EQ(wide.segments[0].longest_gap, 13.0);
}

TEST(RouteHealth, ASegmentWithoutALightIsOneStretchAsLongAsItself) {
    // Lights before the start and past the end project off the segment: not passed.
    const RobotMap map = mapWithLights({{-1, 0}, {25, 0}});
    const RouteHealth h =
        checkRouteHealth(missionOf({segment({0, 0}, {12, 0}), segment({12, 0}, {12, 6})}), map);
    ASSERT_EQ(h.segments.size(), 2u);
    EXPECT_EQ(h.segments[0].lights_passed, 0);
    EXPECT_DOUBLE_EQ(h.segments[0].longest_gap, 12.0);
    EXPECT_TRUE(h.segments[0].warning);
    EXPECT_EQ(h.segments[1].lights_passed, 0);
    // It goes on from the first segment's end: still blind, 12 + 6 m.
    EXPECT_DOUBLE_EQ(h.segments[1].longest_gap, 18.0);
    EXPECT_TRUE(h.segments[1].warning);
    EXPECT_DOUBLE_EQ(h.max_gap, 18.0);
}

TEST(RouteHealth, LightsAtTheEndsAndAlongADiagonal) {
    // 45 degrees, lights at both ends and in the middle: two stretches of half the length.
    const RobotMap map = mapWithLights({{0, 0}, {5, 5}, {10, 10}});
    const RouteHealth h = checkRouteHealth(missionOf({segment({0, 0}, {10, 10})}), map);
    EXPECT_EQ(h.segments[0].lights_passed, 3);
    EXPECT_NEAR(h.segments[0].longest_gap, std::sqrt(50.0), 1e-12);
    EXPECT_FALSE(h.segments[0].warning);
}

TEST(RouteHealth, StepsAreCountedThroughJumps) {
    const RobotMap map = mapWithLights({{0, 0}, {30, 0}});
    const RouteHealth h = checkRouteHealth(
        missionOf({segment({0, 0}, {4, 0}), JumpStep{"l0", "l1", 0.0}, segment({30, 0}, {30, 11})}),
        map);
    ASSERT_EQ(h.segments.size(), 2u);
    EXPECT_EQ(h.segments[1].segment, 1u);
    EXPECT_EQ(h.segments[1].step, 2u);
    EXPECT_EQ(h.segments[1].lights_passed, 1); // l1, at its start
    EXPECT_DOUBLE_EQ(h.segments[1].longest_gap, 11.0);
    EXPECT_TRUE(h.segments[1].warning);
    EXPECT_FALSE(h.segments[0].warning);
    EXPECT_EQ(h.warnings(), 1);
}

TEST(RouteHealth, ASegmentNamingItsLandmarksPassesOnlyThose) {
    // l1 lies on the line but belongs to another pass: the robot does not look for it there.
    const RobotMap map = mapWithLights({{2, 0}, {10, 0}});
    const RouteHealth h = checkRouteHealth(missionOf({segment({0, 0}, {20, 0}, {"l0"})}), map);
    EXPECT_EQ(h.segments[0].lights_passed, 1);
    EXPECT_DOUBLE_EQ(h.segments[0].longest_gap, 18.0);
    // A named record the map does not hold is not passed either.
    const RouteHealth unknown =
        checkRouteHealth(missionOf({segment({0, 0}, {20, 0}, {"l0", "l9"})}), map);
    EXPECT_EQ(unknown.segments[0].lights_passed, 1);
}

TEST(RouteHealth, RefusesMeaninglessParameters) {
    const RobotMap map = mapWithLights({});
    const Mission m = missionOf({segment({0, 0}, {1, 0})});
    EXPECT_THROW(checkRouteHealth(m, map, {-0.1, 10.0}), std::invalid_argument);
    EXPECT_THROW(checkRouteHealth(m, map, {1.0, 0.0}), std::invalid_argument);
    EXPECT_THROW(checkRouteHealth(m, map, {1.0, NAN}), std::invalid_argument);
}

TEST(RouteHealth, ReportObjectHoldsEverySegment) {
    const RobotMap map = mapWithLights({{2, 0.1}, {5, -0.2}, {18, 0.5}});
    const RouteHealth h = checkRouteHealth(
        missionOf({segment({0, 0}, {20, 0}), JumpStep{"l0", "l2", 0.0}, segment({0, 0}, {0, 3})}),
        map);
    const nlohmann::ordered_json j = routeHealthToJson(h);
    ASSERT_EQ(j["health"].size(), 2u);
    EXPECT_EQ(j["health"][0].dump(), R"({"segment":0,"step":0,"length_m":20.0,"lights_passed":3,)"
                                     R"("longest_gap_m":13.0,"warning":true})");
    EXPECT_EQ(j["health"][1]["step"], 2);
    EXPECT_EQ(j["health"][1]["lights_passed"], 0);
    EXPECT_EQ(j["health"][1]["warning"], false);
    EXPECT_EQ(j["max_gap_m"], 13.0);
    EXPECT_EQ(j["limit_m"], 10.0);
    EXPECT_EQ(j["corridor_m"], 1.0);
    EXPECT_EQ(j["warnings"], 1);
}

// A route that goes on past a waypoint is one blind stretch: 6 m + 6 m without a light is 12 m,
// over the limit, flagged on the segment where it crosses it; a jump (made at a light) or a
// light at the joint starts the count again.
TEST(RouteHealth, ABlindStretchAcrossAWaypointIsOneStretch) {
    const RobotMap none = mapWithLights({{-50.0, -50.0}});
    const Mission joined = missionOf({segment({0, 0}, {6, 0}), segment({6, 0}, {12, 0})});
    const RouteHealth h = checkRouteHealth(joined, none);
    ASSERT_EQ(h.segments.size(), 2u);
    EXPECT_DOUBLE_EQ(h.segments[0].longest_gap, 6.0);
    EXPECT_FALSE(h.segments[0].warning);
    EXPECT_DOUBLE_EQ(h.segments[1].longest_gap, 12.0);
    EXPECT_TRUE(h.segments[1].warning);
    EXPECT_DOUBLE_EQ(h.max_gap, 12.0);

    const RobotMap atJoint = mapWithLights({{6.0, 0.0}});
    EXPECT_EQ(checkRouteHealth(joined, atJoint).warnings(), 0);

    const Mission jumped =
        missionOf({segment({0, 0}, {6, 0}), JumpStep{"l1", "l1", 0.0}, segment({6, 0}, {12, 0})});
    EXPECT_EQ(checkRouteHealth(jumped, none).warnings(), 0);
}
