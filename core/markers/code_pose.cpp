#include "markers/code_pose.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <cmath>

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
    // IPPE_SQUARE wants the object points in a fixed order: (-h, h), (h, h), (h, -h), (-h, -h).
    // They are given in a "facing" frame F, the code frame turned half a turn about its x axis
    // (y down, z into the face): a code facing the camera is then a rotation near identity.
    // In the code frame itself it is a rotation near pi, where OpenCV 4.6's IPPE returns a
    // garbage rotation vector for the exact solution (its rot2vec breaks down at pi).
    // F's (-h, h), (h, h), (h, -h), (-h, -h) are the code's (-h, -h), (h, -h), (h, h), (-h, h):
    // our corners 0, 1, 2, 3.
    const double h = 0.5 * size_m;
    const std::vector<cv::Point3d> obj = {{-h, h, 0.0}, {h, h, 0.0}, {h, -h, 0.0}, {-h, -h, 0.0}};
    std::vector<cv::Point2d> img;
    for (const auto& c : corners)
        img.emplace_back(c.x(), c.y());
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
    // The reprojection errors solvePnPGeneric reports for IPPE can be paired with the wrong
    // solution (seen with OpenCV 4.6: the exact pose of noise-free corners reported at 27 px,
    // its mirror at 1.3 px), so each solution's RMS error is measured here.
    std::vector<double> rms(size_t(n), 0.0);
    for (int k = 0; k < n; ++k) {
        std::vector<cv::Point2d> back;
        cv::projectPoints(obj, rvecs[size_t(k)], tvecs[size_t(k)], cv::Mat(camera.cameraMatrix()),
                          camera.distortion(), back);
        double sq = 0.0;
        for (size_t i = 0; i < back.size(); ++i) {
            const cv::Point2d d = back[i] - img[i];
            sq += d.dot(d);
        }
        rms[size_t(k)] = std::sqrt(sq / double(back.size()));
    }
    const size_t best = (n > 1 && rms[1] < rms[0]) ? 1 : 0;
    cv::Mat rot;
    cv::Rodrigues(rvecs[best], rot);
    Eigen::Matrix3d r;
    Eigen::Vector3d t;
    cv::cv2eigen(rot, r);
    cv::cv2eigen(tvecs[best], t);
    CodePose pose;
    // camera_from_code = camera_from_F * F_from_code, F_from_code = diag(1, -1, -1).
    pose.camera_from_code.linear() = r * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
    pose.camera_from_code.translation() = t;
    pose.reprojection_px = rms[best];
    if (n > 1) {
        const double other = rms[1 - best];
        pose.ambiguity = other > 0 ? pose.reprojection_px / other : 1.0;
    }
    return pose;
}

} // namespace waymark
