#pragma once

#include "geometry/pose2.hpp"

#include <Eigen/Geometry>

namespace waymark {

// Frames of the markers modality. Body: on the floor under the robot, x forward, y left, z up.
// Camera: OpenCV's (x right, y down, z forward), at `camera_height` above the floor on the
// head's vertical axis, looking horizontally along the head yaw (positive = to the left).
// Code: as CodePose (x right, y up, z out of the printed face). A code's planar pose is its
// centre on the floor plane and the yaw its face looks toward (world.json's `yaw`).

// Returns the camera's pose in the body frame for a head turned by `head_yaw` radians.
Eigen::Isometry3d bodyFromCamera(double head_yaw, double camera_height);

// Returns the planar pose (x, y, face yaw) of a code in the body frame from its pose in the
// camera frame; the code's height is dropped.
Pose2 planarCodeInBody(const Eigen::Isometry3d& camera_from_code, double head_yaw,
                       double camera_height);

// Returns the 3-D pose of a vertical code whose planar pose in the body frame is
// `code_in_body` and whose centre is `code_height` above the floor.
Eigen::Isometry3d bodyFromCode(const Pose2& code_in_body, double code_height);

} // namespace waymark
