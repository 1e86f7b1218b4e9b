#include "nav/light_localizer.hpp"

#include "lights/pixel_ratio.hpp"

namespace waymark {

Pose2 poseFromLight(const Pose2& lightInMap, const LightDetection& detection,
                    const CameraIntrinsics& camera, double metresPerPixel, double estimateHeading) {
    const Pose2 rel =
        lightInRobotFrame(detection.centroid_px, detection.angle_image, camera, metresPerPixel);
    // lightInMap = robot * rel, so robot heading = light heading - rel heading (modulo pi).
    const double heading = resolveHalfTurn(lightInMap.theta - rel.theta, estimateHeading);
    const Eigen::Vector2d t = lightInMap.t - Eigen::Rotation2Dd(heading) * rel.t;
    return {t, wrapAngle(heading)};
}

} // namespace waymark
