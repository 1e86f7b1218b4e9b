#pragma once

// Test-only depth frames: a 2D wall layout ray-cast into a DepthFrame (tests/core/topo).

#include "geometry/pose2.hpp"
#include "topo/corridor_types.hpp"
#include "topo/depth_frame.hpp"

#include <Eigen/Core>

#include <vector>

namespace waymark::test {

// A vertical wall standing on the floor segment a-b (world metres).
struct WallSegment {
    Eigen::Vector2d a, b;
};

struct DepthSceneOptions {
    int width = 640, height = 480;
    double hfov_deg = 57.0;
    int band_rows = 16;        // rows delivered around the optical centre (first_row set)
    double max_range = 8.0;    // farther hits read 0, as a structured-light sensor's do
    double noise_per_m2 = 0.0; // Gaussian depth noise sigma = noise_per_m2 * d^2 (Kinect ~0.0015)
    double gap_probability = 0.0;     // each pixel independently reads 0
    double gap_run_probability = 0.0; // per column: a run of 3..12 columns reads 0 over the band
    unsigned seed = 1;
};

// The pinhole camera of the options (zero distortion, principal point in the middle).
CameraIntrinsics sceneCamera(const DepthSceneOptions& options);

// Returns the depth (along the optical axis) the camera at `camera` (x forward, heading theta)
// sees of `walls`, in a band of rows around cy; every row of the band sees the same walls.
DepthFrame renderDepthFrame(const std::vector<WallSegment>& walls, const Pose2& camera,
                            const DepthSceneOptions& options = {});

// A corridor 2 half_width wide along +x (walls y = +-half_width from x = -10) reaching a
// junction square [junction_x, junction_x + 2 half_width] whose left (+y), front (+x) and right
// branches, of the same width and 12 m long, are open as `type` says (corridorType bits).
std::vector<WallSegment> junctionLayout(CorridorType type, double junctionX,
                                        double halfWidth = 1.0);

// A straight corridor (2 half_width wide, 40 m long) with a door recess `width` wide and `depth`
// deep in its left (or right) wall starting at x = recessX.
std::vector<WallSegment> doorRecessLayout(double recessX, bool leftSide = true, double width = 0.9,
                                          double depth = 0.6, double halfWidth = 1.0);

} // namespace waymark::test
