#include "markers/code_visibility.hpp"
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

namespace {

// Three codes on two walls of a room.
GlobalMap roomCodes() {
    GlobalMap g;
    for (const auto& [label, pose] :
         {std::pair<std::string, Pose2>{"N1", Pose2(1.0, 3.0, -kPi / 2)},
          {"N2", Pose2(2.2, 3.0, -kPi / 2)},
          {"E1", Pose2(3.5, 1.5, kPi)}}) {
        MappedCode c;
        c.label = label;
        c.pose = pose;
        g.codes[label] = c;
    }
    return g;
}

// What a robot at `robot` sees of the map's codes, exactly (in label order).
std::vector<CodeInBody> seenFrom(const GlobalMap& g, const Pose2& robot) {
    std::vector<CodeInBody> seen;
    for (const auto& [label, c] : g.codes)
        seen.push_back({label, robot.inverse() * c.pose});
    return seen;
}

} // namespace

// Exact measurements: from a start 0.2 m and 0.1 rad off, the refinement lands on the truth.
TEST(MarkerLocalization, RefinementFromSeveralCodesFindsTheExactPose) {
    const GlobalMap g = roomCodes();
    const Pose2 truth(1.5, 1.0, 0.6);
    const Pose2 r = refinePoseFromCodes(g, seenFrom(g, truth), Pose2(1.7, 0.9, 0.5));
    EXPECT_NEAR(r.x(), truth.x(), 1e-6);
    EXPECT_NEAR(r.y(), truth.y(), 1e-6);
    EXPECT_NEAR(angleDiff(r.theta, truth.theta), 0.0, 1e-6);
    // One code alone: nothing to refine with.
    const std::vector<CodeInBody> one{seenFrom(g, truth)[0]};
    EXPECT_EQ(refinePoseFromCodes(g, one, Pose2(1.7, 0.9, 0.5)).x(), 1.7);
}

// The best code's face read 5 degrees off (one image, head-on from afar): its fix alone is
// decimetres away; the other codes' positions pull the fix back to within a few centimetres.
TEST(MarkerLocalization, OtherCodesCorrectOneMisreadFace) {
    const GlobalMap g = roomCodes();
    const Pose2 truth(1.6, 1.2, 1.4);
    std::vector<CodeInBody> seen = seenFrom(g, truth);
    // E1, nearest and most head-on, is the one a single-code fix uses.
    ASSERT_EQ(seen[0].label, "E1");
    seen[0].pose.theta += 5.0 * kPi / 180;
    const Pose2 single = robotPoseFromCode(seen[0].pose, g.codes.at("E1").pose);
    EXPECT_GT((single.t - truth.t).norm(), 0.1);
    const auto fix = localizeFromCodes(g, seen);
    ASSERT_TRUE(fix);
    EXPECT_EQ(fix->label, "E1");
    EXPECT_LT((fix->pose.t - truth.t).norm(), 0.04);
}

// N1's face read as its mirror (turned to the other side of the line of sight, 2 x its 14-degree
// view angle off), as a small code's face flips in some images. The fix starts from the three
// codes' positions and reads the mirror as a mirror: exact. Taken as read, the mirror turned the
// fix and moved it by centimetres.
TEST(MarkerLocalization, AMirroredFaceIsReadAsItsMirror) {
    const GlobalMap g = roomCodes();
    const Pose2 truth(1.5, 1.0, 0.6);
    std::vector<CodeInBody> seen = seenFrom(g, truth);
    ASSERT_EQ(seen[0].label, "E1");
    ASSERT_EQ(seen[1].label, "N1");
    const double read = seen[1].pose.theta;
    seen[1].pose.theta = mirroredFaceYaw(seen[1].pose.t, read);
    ASSERT_NEAR(std::abs(angleDiff(seen[1].pose.theta, read)), 0.49, 0.01);
    const Pose2 r =
        refinePoseFromCodes(g, seen, robotPoseFromCode(seen[1].pose, g.codes.at("N1").pose));
    EXPECT_NEAR((r.t - truth.t).norm(), 0.0, 1e-6);
    EXPECT_NEAR(angleDiff(r.theta, truth.theta), 0.0, 1e-6);
}
