#include "sim/camera_model.hpp"

#include <opencv2/calib3d.hpp>

#include <cmath>

namespace waymark {

std::vector<cv::Point2d> undistortPixels(const std::vector<cv::Point2d>& distorted,
                                         const CameraIntrinsics& camera) {
    if (distorted.empty())
        return {};
    std::vector<cv::Point2d> out;
    const cv::Mat k(camera.cameraMatrix());
    // More iterations than OpenCV's default 5: the renderer and the detector both rely on this
    // inverse, and the default leaves sub-pixel errors at the image corners.
    cv::undistortPoints(
        distorted, out, k, camera.distortion(), cv::noArray(), k,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 1e-9));
    return out;
}

double imageAngleToRobot(double imageAngle) {
    // A direction (du, dv) = (cos a, sin a) maps to robot axes (-dv, -du).
    return std::atan2(-std::cos(imageAngle), -std::sin(imageAngle));
}

} // namespace waymark
