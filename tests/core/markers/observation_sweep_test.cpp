#include "markers/observation_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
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

namespace {

// What the head sees at `yaw` of codes at bearings `codes` (label -> rad): each within half a
// radian of the optical axis, at its pinhole offset.
std::vector<DetectedCode> seenAt(double yaw, const std::map<std::string, double>& codes,
                                 const CameraIntrinsics& camera) {
    std::vector<DetectedCode> seen;
    for (const auto& [label, bearing] : codes)
        if (std::abs(bearing - yaw) < 0.5)
            seen.push_back(codeAt(label, camera.cx, -camera.fx * std::tan(bearing - yaw)));
    return seen;
}

} // namespace

TEST(ObservationSweep, CentresTheHeadOnEachCodeAndGroupsNearbyOnes) {
    CameraIntrinsics camera;
    ObservationSweep s("O1", {0.0, 0.7, -0.7}, 2, 0.08, camera, 0.45);
    // A and B 0.1 rad apart share one group; C stands alone. None sits on a sweep yaw.
    const std::map<std::string, double> codes{{"A", 0.30}, {"B", 0.40}, {"C", -0.45}};
    std::vector<double> yaws;
    while (const auto yaw = s.nextYaw()) {
        yaws.push_back(*yaw);
        s.addImage(seenAt(*yaw, codes, camera));
        ASSERT_LT(yaws.size(), 20u);
    }
    ASSERT_EQ(yaws.size(), 7u);
    EXPECT_NEAR(yaws[3], -0.45, 1e-9);
    EXPECT_NEAR(yaws[4], -0.45, 1e-9);
    EXPECT_NEAR(yaws[5], 0.35, 1e-9); // the middle of A's and B's centring yaws
    EXPECT_NEAR(yaws[6], 0.35, 1e-9);
}

TEST(ObservationSweep, AMarginalCodeGetsAsManyImagesAgain) {
    CameraIntrinsics camera;
    ObservationSweep s("O1", {0.0, 1.0}, 4, 0.08, camera, 0.45);
    // A reads in every image; B (at yaw 1) in its sweep image and then in one image of four.
    int bReads = 0;
    std::vector<double> yaws;
    while (const auto yaw = s.nextYaw()) {
        yaws.push_back(*yaw);
        std::vector<DetectedCode> seen;
        if (*yaw == 0.0)
            seen.push_back(codeAt("A", camera.cx, 0));
        if (*yaw == 1.0 && (yaws.size() == 2 || ++bReads == 2))
            seen.push_back(codeAt("B", camera.cx, 0));
        s.addImage(seen);
        ASSERT_LT(yaws.size(), 30u);
    }
    // Sweep (2), A's four, B's four, then B's four again: A was read 4/4, B 1/4.
    EXPECT_EQ(yaws, (std::vector<double>{0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0,
                                         1.0, 1.0}));
}
