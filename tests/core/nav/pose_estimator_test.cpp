#include "lights/pixel_ratio.hpp"
#include "nav/light_localizer.hpp"
#include "nav/pose_estimator.hpp"
#include "nav/segment_tracker.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace waymark;

namespace {
// Odometry of a robot driving an arc, sampled every 0.05 s, with a constant heading bias.
std::vector<std::pair<double, Pose2>> arcOdometry(int n) {
    std::vector<std::pair<double, Pose2>> out;
    Pose2 p(2.0, 1.0, 0.3);
    for (int i = 0; i < n; ++i) {
        out.push_back({0.05 * i, p});
        p = p * Pose2(0.02, 0.001, 0.004);
    }
    return out;
}
} // namespace

TEST(PoseEstimator, RetroactiveCorrectionEqualsAnImmediateOne) {
    const auto odo = arcOdometry(100);
    const Pose2 measured(2.9, 1.2, 0.41);
    const int captureIndex = 60;

    // Late: the image taken at sample 60 is processed after sample 99 arrived.
    PoseEstimator late;
    for (const auto& [t, p] : odo)
        late.addOdometry(t, p);
    ASSERT_TRUE(late.fuse(odo[captureIndex].first, measured));

    // Immediate: the same measurement fused the moment it was taken, then driving on.
    PoseEstimator now;
    for (int i = 0; i <= captureIndex; ++i)
        now.addOdometry(odo[i].first, odo[i].second);
    ASSERT_TRUE(now.fuse(odo[captureIndex].first, measured));
    for (int i = captureIndex + 1; i < 100; ++i)
        now.addOdometry(odo[i].first, odo[i].second);

    EXPECT_NEAR((late.pose().t - now.pose().t).norm(), 0.0, 1e-12);
    EXPECT_NEAR(angleDiff(late.pose().theta, now.pose().theta), 0.0, 1e-12);
    // And the estimate at the capture time is the measurement itself (gain 1).
    const auto at = late.poseAt(odo[captureIndex].first);
    ASSERT_TRUE(at);
    EXPECT_NEAR((at->t - measured.t).norm(), 0.0, 1e-12);
}

TEST(PoseEstimator, RetroactiveIsNotTheSameAsApplyingTheOldMeasurementNow) {
    // Why retroactive fusion matters: applying a 2-second-old pose as if it were current drops
    // the motion since then.
    const auto odo = arcOdometry(100);
    PoseEstimator late;
    for (const auto& [t, p] : odo)
        late.addOdometry(t, p);
    const Pose2 measuredThen = odo[60].second * Pose2(0.05, 0.0, 0.0);
    late.fuse(odo[60].first, measuredThen);
    const double movedSince = (odo[99].second.t - odo[60].second.t).norm();
    EXPECT_NEAR((late.pose().t - measuredThen.t).norm(), movedSince, 0.1);
}

TEST(PoseEstimator, GainsBlendAndInterpolationBetweenSamples) {
    PoseEstimator e;
    e.addOdometry(0.0, Pose2(0, 0, 0));
    e.addOdometry(1.0, Pose2(1, 0, 0.2));
    const auto mid = e.poseAt(0.5);
    ASSERT_TRUE(mid);
    EXPECT_NEAR(mid->theta, 0.1, 1e-12);
    EXPECT_FALSE(e.poseAt(1.5));
    EXPECT_FALSE(e.fuse(-1.0, Pose2()));
    // Half gains: half way from the estimate to the measurement at t = 1.
    EXPECT_TRUE(e.fuse(1.0, Pose2(1, 1, 0.4), 0.5, 0.5));
    EXPECT_NEAR(e.pose().y(), 0.5, 1e-12);
    EXPECT_NEAR(e.pose().theta, 0.3, 1e-12);
}

TEST(PoseEstimator, JumpReattachesThePose) {
    // pose' = pos(to) + R(r) (pose - pos(from)), theta' = theta + r (DESIGN.md §2).
    PoseEstimator e;
    e.addOdometry(0.0, Pose2(0, 0, 0));
    e.setPose(Pose2(10.5, 0.2, 0.05));
    const Pose2 from(10, 0, 0.0), to(3, 7, 1.0);
    const double r = 1.0;
    const Pose2 jump(to.t - Eigen::Rotation2Dd(r) * from.t, r);
    e.applyTransform(jump);
    const Eigen::Vector2d expect = to.t + Eigen::Rotation2Dd(r) * Eigen::Vector2d(0.5, 0.2);
    EXPECT_NEAR((e.pose().t - expect).norm(), 0.0, 1e-12);
    EXPECT_NEAR(e.pose().theta, 1.05, 1e-12);
}

TEST(LightLocalizer, PoseFromALightHandWorked) {
    // A light at (10, 5) along +x; the robot sees it 1 m ahead, rotated by -0.1 rad in its
    // frame: the robot is at heading 0.1, 1 m behind the light along that heading.
    const CameraIntrinsics k;
    const double r = 0.005;
    LightDetection d;
    d.centroid_px = robotAxesToPixel(Eigen::Vector2d(1.0, 0.0) / r, k);
    // Light direction in the robot frame -0.1 rad: image direction (du, dv) = (-sin, -cos).
    d.angle_image = std::atan2(-std::cos(-0.1), -std::sin(-0.1));
    const Pose2 p = poseFromLight(Pose2(10, 5, 0.0), d, k, r, 0.0);
    EXPECT_NEAR(p.theta, 0.1, 1e-9);
    EXPECT_NEAR(p.x(), 10 - std::cos(0.1), 1e-9);
    EXPECT_NEAR(p.y(), 5 - std::sin(0.1), 1e-9);
    // The light's pi ambiguity resolves toward the estimate: facing the other way.
    const Pose2 q = poseFromLight(Pose2(10, 5, 0.0), d, k, r, 3.0);
    EXPECT_NEAR(angleDiff(q.theta, 0.1 + kPi), 0.0, 1e-9);
    EXPECT_NEAR(q.x(), 10 + std::cos(0.1), 1e-9);
}

TEST(SegmentTracker, FollowsTheLineAndStopsAtTheEnd) {
    SegmentTracker tr({0, 0}, {5, 0});
    Pose2 p(0, 0.3, 0.4); // off the line, badly aligned
    double maxLateralLate = 0;
    for (int i = 0; i < 2000; ++i) {
        const TrackerOutput o = tr.update(p);
        if (o.arrived)
            break;
        p = p * Pose2(o.v * 0.05, 0, o.w * 0.05);
        if (o.along > 3.0)
            maxLateralLate = std::max(maxLateralLate, std::abs(o.lateral));
    }
    EXPECT_NEAR(p.x(), 5.0, 0.02);
    EXPECT_LT(maxLateralLate, 0.05);
}

TEST(SegmentTracker, WaypointApproachBacksUpAfterAnOvershoot) {
    SegmentTracker tr({0, 0}, {5, 0}, {}, true);
    Pose2 p(5.3, 0.1, 0.0);    // a correction just revealed the robot is past the waypoint
    tr.update(Pose2(0, 0, 0)); // aligned: past the initial turn
    TrackerOutput o = tr.update(p);
    EXPECT_LT(o.v, 0.0);
    for (int i = 0; i < 2000 && !o.arrived; ++i) {
        p = p * Pose2(o.v * 0.05, 0, o.w * 0.05);
        o = tr.update(p);
    }
    EXPECT_TRUE(o.arrived);
    EXPECT_LT((p.t - Eigen::Vector2d(5, 0)).norm(), 0.05);
}
