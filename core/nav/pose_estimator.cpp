#include "nav/pose_estimator.hpp"

namespace waymark {

PoseEstimator::PoseEstimator(double historySeconds) : historySeconds_(historySeconds) {}

void PoseEstimator::addOdometry(double t, const Pose2& odometry) {
    history_.push_back({t, odometry});
    while (history_.size() > 2 && history_.front().t < t - historySeconds_)
        history_.pop_front();
}

void PoseEstimator::setPose(const Pose2& pose) {
    const Pose2 odo = history_.empty() ? Pose2() : history_.back().odometry;
    correction_ = pose * odo.inverse();
}

void PoseEstimator::applyTransform(const Pose2& jump) {
    correction_ = jump * correction_;
}

Pose2 PoseEstimator::pose() const {
    return correction_ * (history_.empty() ? Pose2() : history_.back().odometry);
}

std::optional<Pose2> PoseEstimator::odometryAt(double t) const {
    if (history_.empty() || t < history_.front().t - 1e-9 || t > history_.back().t + 1e-9)
        return std::nullopt;
    for (size_t i = 1; i < history_.size(); ++i) {
        const Sample& a = history_[i - 1];
        const Sample& b = history_[i];
        if (t <= b.t + 1e-12) {
            const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
            // Interpolate in a's frame so the heading interpolates along the short way.
            const Pose2 d = a.odometry.inverse() * b.odometry;
            return a.odometry * Pose2(d.t * f, d.theta * f);
        }
    }
    return history_.back().odometry;
}

std::optional<Pose2> PoseEstimator::poseAt(double t) const {
    const auto odo = odometryAt(t);
    if (!odo)
        return std::nullopt;
    return correction_ * *odo;
}

bool PoseEstimator::fuse(double t, const Pose2& measured, double positionGain, double headingGain) {
    const auto odo = odometryAt(t);
    if (!odo)
        return false;
    const Pose2 then = correction_ * *odo;
    const Pose2 fused(then.t + positionGain * (measured.t - then.t),
                      wrapAngle(then.theta + headingGain * angleDiff(measured.theta, then.theta)));
    // The correction carries the fused pose forward through every later odometry increment:
    // that is the replay.
    correction_ = fused * odo->inverse();
    return true;
}

} // namespace waymark
