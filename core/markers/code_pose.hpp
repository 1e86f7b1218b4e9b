#pragma once

#include "camera/camera_model.hpp"

#include <Eigen/Geometry>

#include <array>
#include <optional>

namespace waymark {

// The pose of a square code seen by a camera. The code frame is centred on the symbol, x to
// its right, y to its top (along the solid left bar, away from the L corner), z out of the
// printed face toward the viewer (the ArUco convention). The camera frame is OpenCV's: x right,
// y down, z forward.
struct CodePose {
    Eigen::Isometry3d camera_from_code = Eigen::Isometry3d::Identity();
    double reprojection_px = 0.0; // RMS corner reprojection error of the chosen solution
    // Chosen solution's RMS error over the other planar (IPPE) solution's, in [0, 1]: near 1
    // means the two mirror poses explain the corners equally well (orientation unreliable).
    double ambiguity = 0.0;
};

// Returns the code's corners in its own frame (metres), in DetectedCode's corner order: the
// L corner (bottom-left), bottom-right, top-right, top-left.
std::array<Eigen::Vector3d, 4> codeCornersInCodeFrame(double size_m);

// Returns the pose of a code of side `size_m` from its 4 image corners (DetectedCode order,
// distorted pixels) with solvePnP's IPPE_SQUARE; nothing when the solver fails.
std::optional<CodePose> estimateCodePose(const std::array<Eigen::Vector2d, 4>& corners,
                                         double size_m, const CameraIntrinsics& camera);

} // namespace waymark
