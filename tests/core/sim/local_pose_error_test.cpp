// localPoseError: the estimate carried into the world through the nearest light record.
#include "sim/local_pose_error.hpp"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

// One world light "W" at (10, 5) along x; a robot map whose frame is turned by a quarter turn,
// holding the record "r" of W at (2, 1), and a far record "far" of another light.
struct Fixture {
    World world;
    RobotMap map;
    Fixture() {
        world.lights.push_back({"W", 10.0, 5.0, 0.0});
        world.lights.push_back({"V", 50.0, 5.0, 0.0});
        map.lights.push_back({"r", Pose2(2.0, 1.0, -kPi / 2), 0, std::nullopt, "W"});
        map.lights.push_back({"far", Pose2(40.0, 1.0, 0.0), 1, std::nullopt, "V"});
    }
};
} // namespace

TEST(LocalPoseError, HandWorkedQuarterTurn) {
    const Fixture f;
    // The map is the world turned by +pi/2: the estimate 1 m along the map's +y from the
    // record is 1 m along the world's +x from the light, at (11, 5); the truth is 0.3 m off.
    const Pose2 estimate(2.0, 2.0, kPi / 2);
    const Pose2 truth(11.0, 5.3, 0.0);
    const auto e = localPoseError(estimate, truth, f.map, f.world);
    ASSERT_TRUE(e.has_value());
    EXPECT_NEAR(*e, 0.3, 1e-12);
}

TEST(LocalPoseError, HeadingPicksTheHalfTurn) {
    const Fixture f;
    // Same record, but the robot's heading says the map is the world turned by -pi/2: the
    // estimate then lies 1 m along the world's -x, at (9, 5), where the robot truly is.
    const Pose2 estimate(2.0, 2.0, kPi / 2);
    const Pose2 truth(9.0, 5.0, kPi);
    const auto e = localPoseError(estimate, truth, f.map, f.world);
    ASSERT_TRUE(e.has_value());
    EXPECT_NEAR(*e, 0.0, 1e-12);
}

TEST(LocalPoseError, UsesTheNearestRecord) {
    const Fixture f;
    // Near "far" (map (40, 1), world V (50, 5), frames aligned): 0.5 m ahead in both.
    const auto e = localPoseError(Pose2(40.5, 1.0, 0.0), Pose2(50.5, 5.0, 0.0), f.map, f.world);
    ASSERT_TRUE(e.has_value());
    EXPECT_NEAR(*e, 0.0, 1e-12);
}

TEST(LocalPoseError, NothingWithoutTruthLabels) {
    Fixture f;
    for (auto& l : f.map.lights)
        l.truth.reset();
    EXPECT_FALSE(localPoseError(Pose2(), Pose2(), f.map, f.world).has_value());
    f.map.lights[0].truth = "no-such-light";
    EXPECT_FALSE(localPoseError(Pose2(), Pose2(), f.map, f.world).has_value());
}
