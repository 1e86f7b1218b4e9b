#include "markers/code_pose.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace waymark {

std::array<Eigen::Vector3d, 4> codeCornersInCodeFrame(double size_m) {
    const double h = 0.5 * size_m;
    return {Eigen::Vector3d(-h, -h, 0), Eigen::Vector3d(h, -h, 0), Eigen::Vector3d(h, h, 0),
            Eigen::Vector3d(-h, h, 0)};
}

std::optional<CodePose> estimateCodePose(const std::array<Eigen::Vector2d, 4>& corners,
                                         double size_m, const CameraIntrinsics& camera) {
    if (!(size_m > 0))
        return std::nullopt;
    // IPPE_SQUARE wants the object points in a fixed order: (-h, h), (h, h), (h, -h), (-h, -h),
    // i.e. top-left, top-right, bottom-right, bottom-left: our corners 3, 2, 1, 0.
    const auto object = codeCornersInCodeFrame(size_m);
    std::vector<cv::Point3d> obj;
    std::vector<cv::Point2d> img;
    for (int i : {3, 2, 1, 0}) {
        obj.emplace_back(object[size_t(i)].x(), object[size_t(i)].y(), 0.0);
        img.emplace_back(corners[size_t(i)].x(), corners[size_t(i)].y());
    }
    std::vector<cv::Mat> rvecs, tvecs;
    cv::Mat errors;
    int n = 0;
    try {
        n = cv::solvePnPGeneric(obj, img, cv::Mat(camera.cameraMatrix()), camera.distortion(),
                                rvecs, tvecs, false, cv::SOLVEPNP_IPPE_SQUARE, cv::noArray(),
                                cv::noArray(), errors);
    } catch (const cv::Exception&) {
        return std::nullopt;
    }
    if (n < 1)
        return std::nullopt;
    // solvePnPGeneric sorts the solutions by reprojection error, best first.
    cv::Mat rot;
    cv::Rodrigues(rvecs[0], rot);
    Eigen::Matrix3d r;
    Eigen::Vector3d t;
    cv::cv2eigen(rot, r);
    cv::cv2eigen(tvecs[0], t);
    CodePose pose;
    pose.camera_from_code.linear() = r;
    pose.camera_from_code.translation() = t;
    errors.convertTo(errors, CV_64F);
    pose.reprojection_px = errors.at<double>(0);
    if (n > 1) {
        const double other = errors.at<double>(1);
        pose.ambiguity = other > 0 ? pose.reprojection_px / other : 1.0;
    }
    return pose;
}

} // namespace waymark
