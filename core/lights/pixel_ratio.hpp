#pragma once

#include "camera/camera_model.hpp"
#include "geometry/pose2.hpp"

#include <optional>

namespace waymark {

// Returns the metres-per-pixel ratio at the ceiling from two detections of one light made at
// odometry poses `a` and `b` (paper §3): the light is fixed, so pose_a * (r q_a) = pose_b * (r q_b)
// with q the undistorted pixel offset in robot axes; r is solved by least squares. Returns
// nullopt when the views are too alike (less than `minParallaxPx` pixels of difference).
std::optional<double> metresPerPixelFromTwoViews(const Eigen::Vector2d& pixelA, const Pose2& a,
                                                 const Eigen::Vector2d& pixelB, const Pose2& b,
                                                 const CameraIntrinsics& camera,
                                                 double minParallaxPx = 20.0);

// Returns the pose of a detected light in the frame of the robot that saw it, given the ratio.
Pose2 lightInRobotFrame(const Eigen::Vector2d& pixel, double angleImage,
                        const CameraIntrinsics& camera, double metresPerPixel);

} // namespace waymark
