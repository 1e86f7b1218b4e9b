#include "markers/marker_localization.hpp"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

GlobalMap twoCodeMap() {
    GlobalMap g;
    MappedCode a;
    a.label = "A";
    a.pose = Pose2(2.0, 1.0, -kPi / 2);
    MappedCode b;
    b.label = "B";
    b.pose = Pose2(5.0, 0.0, kPi);
    g.codes["A"] = a;
    g.codes["B"] = b;
    return g;
}

} // namespace

// Hand-worked: a code mapped at (2, 1) facing -y, seen 1 m ahead and 0.5 m to the left of the
// robot with its face toward the robot's right (-pi/2 in the body frame): the robot is at
// (1, 0.5) heading +x.
TEST(MarkerLocalization, PoseFromOneCodeExact) {
    const Pose2 robot = robotPoseFromCode(Pose2(1.0, 0.5, -kPi / 2), Pose2(2.0, 1.0, -kPi / 2));
    EXPECT_NEAR(robot.x(), 1.0, 1e-12);
    EXPECT_NEAR(robot.y(), 0.5, 1e-12);
    EXPECT_NEAR(robot.theta, 0.0, 1e-12);
    // Any robot pose: the code seen from it gives it back.
    const Pose2 truth(0.7, -0.4, 2.5), code(2.0, 1.0, -kPi / 2);
    const Pose2 back = robotPoseFromCode(truth.inverse() * code, code);
    EXPECT_NEAR((back.t - truth.t).norm(), 0, 1e-12);
    EXPECT_NEAR(angleDiff(back.theta, truth.theta), 0, 1e-12);
}

TEST(MarkerLocalization, ChoosesTheMostReliableMappedCode) {
    const GlobalMap g = twoCodeMap();
    const Pose2 truth(1.5, 0.0, 0.0);
    std::vector<CodeInBody> seen = {{"B", truth.inverse() * g.codes.at("B").pose},
                                    {"A", truth.inverse() * g.codes.at("A").pose},
                                    {"unmapped", Pose2(0.5, 0.0, kPi)}};
    const auto fix = localizeFromCodes(g, seen);
    ASSERT_TRUE(fix);
    EXPECT_EQ(fix->label, "A"); // 1.1 m at 27 degrees beats 3.5 m head-on
    EXPECT_NEAR((fix->pose.t - truth.t).norm(), 0, 1e-12);
    EXPECT_NEAR(fix->distance_m, std::hypot(0.5, 1.0), 1e-12);
    EXPECT_NEAR(std::abs(fix->view_angle), std::atan2(0.5, 1.0), 1e-12);
    // A code seen from behind is never used; nothing mapped -> no fix.
    seen[1].pose.theta = 0.0;
    EXPECT_EQ(localizeFromCodes(g, seen)->label, "B");
    EXPECT_FALSE(localizeFromCodes(g, {{"unmapped", Pose2(0.5, 0.0, kPi)}}));
}
