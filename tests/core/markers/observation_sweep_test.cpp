#include "markers/observation_sweep.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace waymark;

namespace {

// A detection whose corners centre `offset` pixels right of the principal point.
DetectedCode codeAt(const std::string& label, double cx, double offset) {
    DetectedCode c;
    c.label = label;
    for (auto& p : c.corners)
        p = Eigen::Vector2d(cx + offset, 480.0);
    return c;
}

} // namespace

TEST(ObservationSweep, SweepsThenReadsEachCodeAtItsBestYaw) {
    CameraIntrinsics camera;
    camera.cx = 640;
    ObservationSweep s("O1", {0.0, 0.7, -0.7}, 2, 0.08, camera, 0.45);
    std::vector<double> yaws;
    // A is seen at 0 (far off-centre) and at 0.7 (near the centre); B only at -0.7.
    while (const auto yaw = s.nextYaw()) {
        yaws.push_back(*yaw);
        std::vector<DetectedCode> seen;
        if (*yaw == 0.0)
            seen = {codeAt("A", camera.cx, 300)};
        else if (*yaw == 0.7)
            seen = {codeAt("A", camera.cx, -10), codeAt("B", camera.cx, 500)};
        else
            seen = {codeAt("B", camera.cx, 20)};
        s.addImage(seen);
        ASSERT_LT(yaws.size(), 20u);
    }
    // The sweep, then two images at each best yaw in ascending order (B: -0.7, A: 0.7).
    EXPECT_EQ(yaws, (std::vector<double>{0.0, 0.7, -0.7, -0.7, -0.7, 0.7, 0.7}));
    EXPECT_EQ(s.images(), 7);
    EXPECT_EQ(s.name(), "O1");
}

TEST(ObservationSweep, NothingSeenEndsAfterTheSweep) {
    CameraIntrinsics camera;
    ObservationSweep s("P3", {0.0, 0.7}, 15, 0.08, camera, 0.45);
    int n = 0;
    while (s.nextYaw() && n < 10)
        s.addImage({}), ++n;
    EXPECT_EQ(n, 2);
    EXPECT_FALSE(s.nextYaw());
    EXPECT_TRUE(s.finish().map.codes.empty());
}
