#include "lights/light_detector.hpp"
#include "lights/pixel_ratio.hpp"
#include "sim/ceiling_camera.hpp"

#include <gtest/gtest.h>

using namespace waymark;

TEST(PixelRatio, HandWorkedTwoViews) {
    // A light 1 m ahead of pose a; the robot then moves 0.5 m forward. With r = 0.005 m/px the
    // light is 200 px above the centre, then 100 px: r = 0.5 m / 100 px.
    const CameraIntrinsics k;
    const Pose2 a(0, 0, 0), b(0.5, 0, 0);
    const Eigen::Vector2d pa = robotAxesToPixel({200, 0}, k), pb = robotAxesToPixel({100, 0}, k);
    const auto r = metresPerPixelFromTwoViews(pa, a, pb, b, k);
    ASSERT_TRUE(r);
    EXPECT_NEAR(*r, 0.005, 1e-12);
}

TEST(PixelRatio, RotatedViewsOfOneLight) {
    const CameraIntrinsics k;
    const double ratio = 0.0055;
    const Eigen::Vector2d light(3.0, 2.0);
    const Pose2 a(2.4, 1.7, 0.3), b(3.3, 2.2, -0.8);
    auto pixel = [&](const Pose2& p) { return robotAxesToPixel(p.inverse() * light / ratio, k); };
    const auto r = metresPerPixelFromTwoViews(pixel(a), a, pixel(b), b, k);
    ASSERT_TRUE(r);
    EXPECT_NEAR(*r, ratio, 1e-12);
    // The same view twice carries no information.
    EXPECT_FALSE(metresPerPixelFromTwoViews(pixel(a), a, pixel(a), a, k));
}

TEST(PixelRatio, FromRenderedImagesWithinOnePercent) {
    World w;
    w.lights.push_back({"L1", 1.0, 0.1, 0.2, 1.2, 0.15});
    CeilingCamera cam({}, 9);
    const Pose2 a(0.6, 0, 0), b(1.4, 0.05, 0.1);
    const auto da = detectLight(cam.render(w, a), cam.spec().intrinsics);
    const auto db = detectLight(cam.render(w, b), cam.spec().intrinsics);
    ASSERT_TRUE(da.light && db.light);
    const auto r = metresPerPixelFromTwoViews(da.light->centroid_px, a, db.light->centroid_px, b,
                                              cam.spec().intrinsics);
    ASSERT_TRUE(r);
    EXPECT_NEAR(*r, cam.trueMetresPerPixel(w), 0.01 * cam.trueMetresPerPixel(w));
}
