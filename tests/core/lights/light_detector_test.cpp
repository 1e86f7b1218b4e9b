#include "../sim/one_light_world.hpp"
#include "lights/light_detector.hpp"
#include "lights/pixel_ratio.hpp"
#include "sim/ceiling_camera.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace waymark;

using waymark::testing::oneLight;

TEST(LightDetector, CentroidWithinOnePixelAndAngleWithinOneDegree) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> ux(-0.5, 0.5), uy(-0.6, 0.6), ua(-kPi, kPi);
    CeilingCamera cam({}, 3);
    const CameraIntrinsics& k = cam.spec().intrinsics;
    int tested = 0;
    double worstPx = 0, worstDeg = 0;
    while (tested < 60) {
        const World w = oneLight(ux(rng), uy(rng), ua(rng));
        const Pose2 robot(0, 0, 0);
        const auto vis = cam.visibleLights(w, robot);
        if (vis.empty() || !vis[0].inside)
            continue;
        const DetectionResult r = detectLight(cam.render(w, robot), k);
        ASSERT_EQ(r.outcome, DetectionOutcome::Found)
            << "light at " << w.lights[0].x << "," << w.lights[0].y;
        worstPx = std::max(worstPx, (r.light->centroid_px - vis[0].centre_px).norm());
        worstDeg = std::max(
            worstDeg, std::abs(halfTurnDiff(r.light->angle_image, vis[0].angle_image)) * 180 / kPi);
        ++tested;
    }
    EXPECT_LT(worstPx, 1.0);
    EXPECT_LT(worstDeg, 1.0);
}

TEST(LightDetector, NothingOnAnEmptyCeiling) {
    World w = oneLight(30.0, 0.0, 0.0); // far out of view
    CeilingCamera cam({}, 4);
    for (int i = 0; i < 20; ++i) {
        const auto r = detectLight(cam.render(w, Pose2()), cam.spec().intrinsics);
        // The reason, not just "not found": a bare ceiling has nothing to threshold.
        EXPECT_EQ(r.outcome, DetectionOutcome::NoContrast) << toString(r.outcome);
        EXPECT_FALSE(r.light);
        EXPECT_FALSE(r.light.has_value());
    }
}

TEST(LightDetector, RejectsALightTouchingTheBorder) {
    // The tube's centre 1.1 m ahead: its far end leaves the top of the image.
    const World w = oneLight(1.1, 0.0, 0.0);
    CeilingCamera cam({}, 4);
    const auto vis = cam.visibleLights(w, Pose2());
    ASSERT_EQ(vis.size(), 1u);
    ASSERT_FALSE(vis[0].inside);
    const auto r = detectLight(cam.render(w, Pose2()), cam.spec().intrinsics);
    EXPECT_EQ(r.outcome, DetectionOutcome::TouchesBorder);
}

// Issue "lights at real-world odometry", 2 % noise: the robot 1.9 m off the line saw only the
// end of the next tube in a corner of the frame, too short for an axis. What is seen still says
// where the light is: the centroid of the seen part, inside the frame, on the light's side.
TEST(LightDetector, ATubeCutShortByTheBorderStillGivesWhereItsSeenPartIs) {
    const World w = oneLight(1.75, 1.0, 0.0); // only its near end is in the frame's top
    CeilingCamera cam({}, 4);
    const auto r = detectLight(cam.render(w, Pose2()), cam.spec().intrinsics);
    EXPECT_EQ(r.outcome, DetectionOutcome::TouchesBorder);
    EXPECT_FALSE(r.light.has_value());
    EXPECT_FALSE(r.partial.has_value()); // too short to trust its axis
    ASSERT_TRUE(r.edge.has_value());
    const Pose2 rel = lightInRobotFrame(r.edge->centroid_px, 0.0, cam.spec().intrinsics,
                                        cam.trueMetresPerPixel(w));
    // Ahead and to the left, as the light is, and within half a tube of its centre.
    EXPECT_GT(rel.x(), 0.5);
    EXPECT_GT(rel.y(), 0.5);
    EXPECT_LT((rel.t - Eigen::Vector2d(1.75, 1.0)).norm(), 0.6);
}

// Issue "lights at real-world odometry": a robot a metre off the line sees the next tube cut by
// the frame. The cut tube still gives its axis: the heading and the offset across it.
TEST(LightDetector, ATubeCutByTheBorderStillGivesItsAxis) {
    for (const auto& [x, y, theta] :
         {std::tuple{1.1, 0.3, 0.0}, std::tuple{1.15, -0.2, 0.1}, std::tuple{0.2, 1.6, 1.45}}) {
        const World w = oneLight(x, y, theta);
        CeilingCamera cam({}, 4);
        const auto vis = cam.visibleLights(w, Pose2());
        ASSERT_EQ(vis.size(), 1u);
        ASSERT_FALSE(vis[0].inside);
        const auto r = detectLight(cam.render(w, Pose2()), cam.spec().intrinsics);
        EXPECT_EQ(r.outcome, DetectionOutcome::TouchesBorder);
        EXPECT_FALSE(r.light.has_value()); // never a light position: the centroid is biased
        ASSERT_TRUE(r.partial.has_value()) << x << " " << y;
        const Pose2 rel = lightInRobotFrame(r.partial->centroid_px, r.partial->angle_image,
                                            cam.spec().intrinsics, cam.trueMetresPerPixel(w));
        EXPECT_NEAR(halfTurnDiff(rel.theta, theta), 0.0, 0.03) << x << " " << y;
        // The seen centroid lies on the tube's axis, within half a tube of its centre.
        const Eigen::Vector2d axis(std::cos(theta), std::sin(theta));
        const Eigen::Vector2d d = rel.t - Eigen::Vector2d(x, y);
        EXPECT_LT(std::abs(axis.x() * d.y() - axis.y() * d.x()), 0.04) << x << " " << y;
        EXPECT_LT(std::abs(axis.dot(d)), 0.6) << x << " " << y;
    }
}

TEST(LightDetector, SunlitCeilingDefeatsTheThreshold) {
    // The paper's failure case: a tube next to a sunny window cannot be binarised.
    World w = oneLight(0.0, 0.3, 0.0);
    w.windows.push_back({0.0, 1.0, 1.5, 1.2});
    CeilingCamera cam({}, 4);
    const auto r = detectLight(cam.render(w, Pose2()), cam.spec().intrinsics);
    // The window's glare floods the threshold (the paper's failure), not some other refusal.
    EXPECT_EQ(r.outcome, DetectionOutcome::TooManyPixels) << toString(r.outcome);
    EXPECT_FALSE(r.light);
}

TEST(LightDetector, ThresholdFollowsExposure) {
    const World w = oneLight(0.0, 0.0, 0.4);
    CeilingCameraSpec dim;
    dim.exposure = 0.55;
    CeilingCamera bright({}, 2), dark(dim, 2);
    const auto rb = detectLight(bright.render(w, Pose2()), bright.spec().intrinsics);
    const auto rd = detectLight(dark.render(w, Pose2()), dark.spec().intrinsics);
    ASSERT_TRUE(rb.light && rd.light);
    EXPECT_LT(rd.light->threshold, rb.light->threshold);
    EXPECT_LT((rb.light->centroid_px - rd.light->centroid_px).norm(), 0.5);
}

TEST(LightDetector, RejectsAWrongImageType) {
    EXPECT_THROW(detectLight(cv::Mat(), CameraIntrinsics{}), std::invalid_argument);
    EXPECT_THROW(detectLight(cv::Mat(10, 10, CV_32F), CameraIntrinsics{}), std::invalid_argument);
}
