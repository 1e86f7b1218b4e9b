#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <vector>

namespace waymark {

// Pinhole intrinsics with OpenCV's radial/tangential distortion (k1, k2, p1, p2, k3).
struct CameraIntrinsics {
    int width = 640, height = 480;
    double fx = 400, fy = 400, cx = 319.5, cy = 239.5;
    double k1 = -0.20, k2 = 0.05, p1 = 0.0, p2 = 0.0, k3 = 0.0;

    // Returns the 3x3 camera matrix.
    cv::Matx33d cameraMatrix() const { return {fx, 0, cx, 0, fy, cy, 0, 0, 1}; }
    // Returns the distortion coefficients in OpenCV order.
    cv::Mat distortion() const { return (cv::Mat_<double>(1, 5) << k1, k2, p1, p2, k3); }
};

// Returns intrinsics from an OpenCV camera matrix (3x3, CV_64F) and distortion vector
// (k1, k2, p1, p2[, k3], CV_64F) for images of `size`: the inverse of cameraMatrix()/distortion().
CameraIntrinsics intrinsicsFromOpenCv(const cv::Mat& k, const cv::Mat& dist, cv::Size size);

// Returns distorted pixel positions as undistorted (ideal pinhole) pixel positions.
std::vector<cv::Point2d> undistortPixels(const std::vector<cv::Point2d>& distorted,
                                         const CameraIntrinsics& camera);

// Returns an undistorted (ideal) pixel position, in robot axes and pixel units: the upward
// camera sees forward (+x) toward the image top and left (+y) toward the image left.
inline Eigen::Vector2d pixelToRobotAxes(const Eigen::Vector2d& px, const CameraIntrinsics& c) {
    return {-(px.y() - c.cy), -(px.x() - c.cx)};
}

// Inverse of pixelToRobotAxes.
inline Eigen::Vector2d robotAxesToPixel(const Eigen::Vector2d& q, const CameraIntrinsics& c) {
    return {c.cx - q.y(), c.cy - q.x()};
}

// Returns an image direction angle (radians, image axes) as a direction in robot axes.
double imageAngleToRobot(double imageAngle);

} // namespace waymark
