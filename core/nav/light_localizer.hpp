#pragma once

#include "geometry/pose2.hpp"
#include "lights/light_detector.hpp"

namespace waymark {

// Returns the robot pose in robot-map coordinates from one detected light (paper §5): the
// light's pose in the map, its pose in the robot frame from the image, the orientation's
// ambiguity modulo pi resolved toward the current estimate's heading.
Pose2 poseFromLight(const Pose2& lightInMap, const LightDetection& detection,
                    const CameraIntrinsics& camera, double metresPerPixel, double estimateHeading);

} // namespace waymark
