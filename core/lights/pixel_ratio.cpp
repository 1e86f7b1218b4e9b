#include "lights/pixel_ratio.hpp"

namespace waymark {

std::optional<double> metresPerPixelFromTwoViews(const Eigen::Vector2d& pixelA, const Pose2& a,
                                                 const Eigen::Vector2d& pixelB, const Pose2& b,
                                                 const CameraIntrinsics& camera,
                                                 double minParallaxPx) {
    const Eigen::Vector2d qa = a.rotation() * pixelToRobotAxes(pixelA, camera);
    const Eigen::Vector2d qb = b.rotation() * pixelToRobotAxes(pixelB, camera);
    const Eigen::Vector2d d = qa - qb; // r * d = b.t - a.t
    if (d.norm() < minParallaxPx)
        return std::nullopt;
    const double r = d.dot(b.t - a.t) / d.squaredNorm();
    if (!(r > 0))
        return std::nullopt;
    return r;
}

Pose2 lightInRobotFrame(const Eigen::Vector2d& pixel, double angleImage,
                        const CameraIntrinsics& camera, double metresPerPixel) {
    return {pixelToRobotAxes(pixel, camera) * metresPerPixel,
            wrapHalfTurn(imageAngleToRobot(angleImage))};
}

} // namespace waymark
