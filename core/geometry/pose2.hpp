#pragma once

#include "geometry/angles.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace waymark {

// A rigid transform of the plane (SE(2)): rotate by `theta`, then translate by `t`.
// As a pose it places a frame (robot, light) in its parent frame (map).
struct Pose2 {
    Eigen::Vector2d t = Eigen::Vector2d::Zero();
    double theta = 0.0;

    Pose2() = default;
    Pose2(double x, double y, double th) : t(x, y), theta(th) {}
    Pose2(const Eigen::Vector2d& translation, double th) : t(translation), theta(th) {}

    double x() const { return t.x(); }
    double y() const { return t.y(); }

    // Returns the rotation part as a 2x2 matrix.
    Eigen::Matrix2d rotation() const { return Eigen::Rotation2Dd(theta).toRotationMatrix(); }

    // Returns this * other: `other` expressed in this pose's parent frame.
    Pose2 operator*(const Pose2& other) const {
        return {t + rotation() * other.t, wrapAngle(theta + other.theta)};
    }

    // Returns the point `p` (in this pose's frame) expressed in the parent frame.
    Eigen::Vector2d operator*(const Eigen::Vector2d& p) const { return t + rotation() * p; }

    // Returns the inverse transform, so that inverse() * (*this) is the identity.
    Pose2 inverse() const {
        const Eigen::Matrix2d rt = rotation().transpose();
        return {-(rt * t), wrapAngle(-theta)};
    }

    // Returns the 3x3 homogeneous matrix of this transform.
    Eigen::Matrix3d matrix() const {
        Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
        m.topLeftCorner<2, 2>() = rotation();
        m.topRightCorner<2, 1>() = t;
        return m;
    }
};

// Returns the pose of `b` relative to `a`: a.inverse() * b.
inline Pose2 relativePose(const Pose2& a, const Pose2& b) {
    return a.inverse() * b;
}

} // namespace waymark
