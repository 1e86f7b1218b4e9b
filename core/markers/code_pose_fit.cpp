#include "markers/code_pose_fit.hpp"

#include "geometry/angles.hpp"
#include "markers/code_pose.hpp"
#include "markers/head_geometry.hpp"

#include <Eigen/Dense>
#include <opencv2/calib3d.hpp>

#include <cmath>

namespace waymark {

namespace {

// Unknowns: x, y, face yaw, centre height.
using Params = Eigen::Vector4d;

// The corners' reprojection residuals (px) of every sample for the code at `q`.
Eigen::VectorXd residuals(const std::vector<CodeSample>& samples, const Params& q, double size_m,
                          const CameraIntrinsics& camera, double camera_height) {
    const Eigen::Isometry3d body_from_code = bodyFromCode(Pose2(q(0), q(1), q(2)), q(3));
    const auto corners = codeCornersInCodeFrame(size_m);
    const cv::Mat K(camera.cameraMatrix());
    const cv::Mat dist = camera.distortion();
    Eigen::VectorXd r(8 * samples.size());
    for (size_t i = 0; i < samples.size(); ++i) {
        const Eigen::Isometry3d camera_from_code =
            bodyFromCamera(samples[i].head_yaw, camera_height).inverse() * body_from_code;
        std::vector<cv::Point3d> obj;
        for (const auto& c : corners) {
            const Eigen::Vector3d p = camera_from_code * c;
            obj.emplace_back(p.x(), p.y(), p.z());
        }
        std::vector<cv::Point2d> img;
        cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, dist, img);
        for (size_t k = 0; k < 4; ++k) {
            r(Eigen::Index(8 * i + 2 * k)) = img[k].x - samples[i].corners[k].x();
            r(Eigen::Index(8 * i + 2 * k + 1)) = img[k].y - samples[i].corners[k].y();
        }
    }
    return r;
}

} // namespace

CodePoseFit fitCodeOverImages(const std::vector<CodeSample>& samples, const Pose2& start,
                              double start_height, double size_m, const CameraIntrinsics& camera,
                              double camera_height, int iterations) {
    Params q(start.x(), start.y(), start.theta, start_height);
    Eigen::VectorXd r = residuals(samples, q, size_m, camera, camera_height);
    double cost = r.squaredNorm();
    // Central differences: steps far below the pose's noise, far above rounding.
    const Params step(1e-5, 1e-5, 1e-6, 1e-5);
    for (int it = 0; it < iterations && !samples.empty(); ++it) {
        Eigen::MatrixXd J(r.size(), 4);
        for (int k = 0; k < 4; ++k) {
            Params a = q, b = q;
            a(k) += step(k);
            b(k) -= step(k);
            J.col(k) = (residuals(samples, a, size_m, camera, camera_height) -
                        residuals(samples, b, size_m, camera, camera_height)) /
                       (2.0 * step(k));
        }
        const Params delta = (J.transpose() * J).ldlt().solve(-J.transpose() * r);
        if (!delta.allFinite())
            break;
        const Params next = q + delta;
        const Eigen::VectorXd rn = residuals(samples, next, size_m, camera, camera_height);
        if (!(rn.squaredNorm() < cost))
            break; // no better: q is the minimum (to the solver's precision)
        q = next;
        r = rn;
        const bool converged = cost - rn.squaredNorm() < 1e-12 * (1.0 + cost);
        cost = rn.squaredNorm();
        if (converged)
            break;
    }
    CodePoseFit out;
    out.pose = Pose2(q(0), q(1), wrapAngle(q(2)));
    out.height_m = q(3);
    out.rms_px = samples.empty() ? 0.0 : std::sqrt(cost / double(4 * samples.size()));
    return out;
}

} // namespace waymark
