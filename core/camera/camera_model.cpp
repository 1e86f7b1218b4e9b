#include "camera/camera_model.hpp"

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

CameraIntrinsics intrinsicsFromOpenCv(const cv::Mat& k, const cv::Mat& dist, cv::Size size) {
    CameraIntrinsics cam;
    cam.width = size.width;
    cam.height = size.height;
    cam.fx = k.at<double>(0, 0);
    cam.fy = k.at<double>(1, 1);
    cam.cx = k.at<double>(0, 2);
    cam.cy = k.at<double>(1, 2);
    const double* d = dist.ptr<double>();
    cam.k1 = d[0];
    cam.k2 = d[1];
    cam.p1 = d[2];
    cam.p2 = d[3];
    cam.k3 = dist.total() > 4 ? d[4] : 0.0;
    return cam;
}

double imageAngleToRobot(double imageAngle) {
    // A direction (du, dv) = (cos a, sin a) maps to robot axes (-dv, -du).
    return std::atan2(-std::cos(imageAngle), -std::sin(imageAngle));
}

} // namespace waymark
