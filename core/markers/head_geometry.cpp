#include "markers/head_geometry.hpp"

#include <cmath>

namespace waymark {

Eigen::Isometry3d bodyFromCamera(double head_yaw, double camera_height) {
    const double c = std::cos(head_yaw), s = std::sin(head_yaw);
    Eigen::Matrix3d r;
    // Columns: the camera's x (right), y (down) and z (forward) axes in the body frame.
    r.col(0) = Eigen::Vector3d(s, -c, 0.0);
    r.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);
    r.col(2) = Eigen::Vector3d(c, s, 0.0);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = r;
    t.translation() = Eigen::Vector3d(0.0, 0.0, camera_height);
    return t;
}

Pose2 planarCodeInBody(const Eigen::Isometry3d& camera_from_code, double head_yaw,
                       double camera_height) {
    const Eigen::Isometry3d body_from_code =
        bodyFromCamera(head_yaw, camera_height) * camera_from_code;
    const Eigen::Vector3d normal = body_from_code.linear().col(2);
    return {body_from_code.translation().head<2>(), std::atan2(normal.y(), normal.x())};
}

Eigen::Isometry3d bodyFromCode(const Pose2& code_in_body, double code_height) {
    const double c = std::cos(code_in_body.theta), s = std::sin(code_in_body.theta);
    Eigen::Matrix3d r;
    // z: the face normal; y: up; x = y cross z, the right-hand side of a viewer facing it.
    r.col(2) = Eigen::Vector3d(c, s, 0.0);
    r.col(1) = Eigen::Vector3d(0.0, 0.0, 1.0);
    r.col(0) = r.col(1).cross(r.col(2));
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = r;
    t.translation() = Eigen::Vector3d(code_in_body.x(), code_in_body.y(), code_height);
    return t;
}

} // namespace waymark
