#pragma once

#include "geometry/angles.hpp"

#include <Eigen/Core>

namespace waymark {

// When a robot reads a code: the detector's proven range and view angle (paper §III-A: 2.5 m
// and pi/4 for 8 cm codes at 1280x960).
struct CodeVisibility {
    double range_m = 2.5;       // farthest readable distance, camera to code centre
    double min_range_m = 0.3;   // nearer, the code fills too much of the image to be found
    double max_angle = kPi / 4; // largest angle between the face's normal and the line of sight
};

// Returns the visibility of codes of side `size_m`: the range scales with the side (the
// detector needs the same pixels per module), the angle stays pi/4.
CodeVisibility visibilityForCodeSize(double size_m);

// Returns the signed angle between a code's face direction `face_yaw` and the line of sight
// from the viewer back to it, `code_from_viewer` being the code's position relative to the
// viewer (same frame as the yaw); 0 when the viewer is at the code.
double codeViewAngle(const Eigen::Vector2d& code_from_viewer, double face_yaw);

// Returns the face direction of a code's mirror pose: the face turned to the other side of the
// line of sight, by twice the view angle. A small code seen at its own height has this second
// planar (IPPE) solution almost as good as the true one, and noise makes it win in some views;
// positions are the same under both.
double mirroredFaceYaw(const Eigen::Vector2d& code_from_viewer, double face_yaw);

} // namespace waymark
