#pragma once

#include "geometry/pose2.hpp"
#include "sim/corridor_walls.hpp"
#include "sim/wall_raycast.hpp"
#include "topo/depth_frame.hpp"

#include <random>
#include <vector>

namespace waymark {

// A Kinect-like depth camera looking along the robot's heading (topological modality). The
// noise model is Nguyen et al.'s for the Kinect: sd = noise_base + noise_quad * (z - 0.4)^2.
struct DepthCameraSpec {
    int width = 640, height = 480;
    double hfov_deg = 57.0, vfov_deg = 43.0;
    double min_range = 0.5, max_range = 8.0; // m; nothing is measured outside
    double height_m = 0.5;                   // optical centre above the floor
    double noise_base = 0.0012, noise_quad = 0.0019;
    double grazing_deg = 78.0; // beyond this angle between ray and wall normal: no return
    int edge_gap_px = 2;       // columns lost on the far side of a depth jump (shadowing)
    double dropout = 0.01;     // share of pixels missing at random
    bool noise = true;         // false: exact depths and only the geometric gaps

    // Returns the pinhole model of the full image (no distortion).
    CameraIntrinsics intrinsics() const;
};

// Renders rows [firstRow, firstRow + rows) of the depth image seen from `pose` (the camera at
// the robot's position, looking along its heading) among `walls`, with a floor and a ceiling at
// `ceilingHeight`. Noise and dropouts draw from `rng`; the frame is stamped `t`.
DepthFrame renderDepth(const std::vector<WallSegment>& walls, double ceilingHeight,
                       const Pose2& pose, const DepthCameraSpec& spec, int firstRow, int rows,
                       std::mt19937& rng, double t = 0.0);

} // namespace waymark
