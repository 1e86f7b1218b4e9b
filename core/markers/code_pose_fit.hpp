#pragma once

#include "camera/camera_model.hpp"
#include "geometry/pose2.hpp"
#include "markers/code_averaging.hpp"

#include <vector>

namespace waymark {

// A vertical code's planar pose in the body frame fitted to every image of it at once, and the
// fit's RMS corner reprojection error (px).
struct CodePoseFit {
    Pose2 pose;
    double height_m = 0.0;
    double rms_px = 0.0;
};

// Returns the planar pose (and centre height) of a vertical code of side `size_m` that best
// reprojects the corners of all `samples` (each taken at its head yaw from one standing point),
// by Gauss-Newton from `start` and `start_height`. One pose for all images, where each image's own
// planar pose has a mirror twin that noise makes win near a head-on view: taken one image at a
// time and averaged, near head-on faces are biased toward one twin or a mix of both.
CodePoseFit fitCodeOverImages(const std::vector<CodeSample>& samples, const Pose2& start,
                              double start_height, double size_m, const CameraIntrinsics& camera,
                              double camera_height, int iterations = 15);

} // namespace waymark
