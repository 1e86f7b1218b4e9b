#include "one_light_world.hpp"
#include "sim/ceiling_camera.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

using namespace waymark;

using waymark::testing::oneLight;

TEST(CeilingCamera, SameSeedSameImage) {
    const World w = oneLight(0.2, 0.1, 0.3);
    CeilingCamera a({}, 5), b({}, 5), c({}, 6);
    const cv::Mat ia = a.render(w, Pose2()), ib = b.render(w, Pose2()), ic = c.render(w, Pose2());
    EXPECT_EQ(cv::norm(ia, ib, cv::NORM_L1), 0.0);
    EXPECT_GT(cv::norm(ia, ic, cv::NORM_L1), 0.0);
}

TEST(CeilingCamera, LightAheadAppearsAboveTheCentre) {
    const World w = oneLight(0.8, 0.0, 0.0);
    CeilingCamera cam({}, 1);
    const auto vis = cam.visibleLights(w, Pose2());
    ASSERT_EQ(vis.size(), 1u);
    const double r = cam.trueMetresPerPixel(w);
    EXPECT_NEAR(r, 2.2 / 400.0, 1e-12);
    EXPECT_NEAR(vis[0].centre_px.x(), 319.5, 1e-9);
    EXPECT_NEAR(vis[0].centre_px.y(), 239.5 - 0.8 / r, 1e-9);
    // A tube along the robot's heading runs vertically in the image.
    EXPECT_NEAR(std::abs(vis[0].angle_image), kPi / 2, 1e-9);
    const cv::Mat img = cam.render(w, Pose2());
    EXPECT_GT(img.at<uchar>(cvRound(vis[0].centre_px.y()), 320), 200); // bright tube
    EXPECT_LT(img.at<uchar>(240, 320), 100);                           // dark ceiling
}

TEST(CeilingCamera, SunlitWindowBrightensTheCeiling) {
    World w = oneLight(5.0, 0.0, 0.0);
    w.windows.push_back({0.0, 0.0, 2.0, 1.0});
    CeilingCamera cam({}, 1);
    const cv::Mat img = cam.render(w, Pose2());
    EXPECT_GT(cv::mean(img)[0], 150.0);
}
