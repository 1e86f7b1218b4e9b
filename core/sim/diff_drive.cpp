#include "sim/diff_drive.hpp"

#include <cmath>

namespace waymark {

Pose2 integrateWheels(const Pose2& p, double left, double right, double wheelBase) {
    const double d = 0.5 * (left + right);
    const double dth = (right - left) / wheelBase;
    // Exact arc: chord length 2 R sin(dth/2) along the mid heading.
    const double chord = std::abs(dth) < 1e-9 ? d : d * std::sin(dth / 2.0) / (dth / 2.0);
    const double mid = p.theta + dth / 2.0;
    return {p.x() + chord * std::cos(mid), p.y() + chord * std::sin(mid), wrapAngle(p.theta + dth)};
}

DiffDriveRobot::DiffDriveRobot(const RobotSpec& spec, const Pose2& start, unsigned seed)
    : spec_(spec), odometry_(spec.odometry, seed), truth_(start), odom_(start) {}

void DiffDriveRobot::step(double v, double w, double dt) {
    const double half = 0.5 * w * spec_.wheel_base;
    const double left = (v - half) * dt;
    const double right = (v + half) * dt;
    truth_ = integrateWheels(truth_, left, right, spec_.wheel_base);
    const auto [ml, mr] = odometry_.measure(left, right);
    odom_ = integrateWheels(odom_, ml, mr, spec_.wheel_base);
    distance_ += std::abs(v * dt);
    time_ += dt;
}

} // namespace waymark
