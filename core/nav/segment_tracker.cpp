#include "nav/segment_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace waymark {

SegmentTracker::SegmentTracker(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                               TrackerParams params, bool precise)
    : from_(from), length_((to - from).norm()), params_(params), precise_(precise) {
    dir_ = length_ > 0 ? Eigen::Vector2d((to - from) / length_) : Eigen::Vector2d(1, 0);
}

TrackerOutput SegmentTracker::update(const Pose2& estimate) {
    TrackerOutput out;
    const Eigen::Vector2d rel = estimate.t - from_;
    out.along = rel.dot(dir_);
    out.lateral = dir_.x() * rel.y() - dir_.y() * rel.x();
    out.remaining = length_ - out.along;
    const double lineHeading = std::atan2(dir_.y(), dir_.x());
    if (precise_ && out.remaining < -params_.arrive_tolerance && !turning_) {
        // Overshot (a correction moved the estimate past the waypoint): back up along the line.
        out.v = -std::max(0.03, std::min(params_.reverse_speed, -out.remaining));
        out.w = std::clamp(params_.heading_gain * angleDiff(lineHeading, estimate.theta),
                           -params_.max_turn_rate, params_.max_turn_rate);
        return out;
    }
    if (out.remaining <= params_.arrive_tolerance) {
        out.arrived = true;
        return out;
    }
    const double desired = lineHeading - std::atan(params_.lateral_gain * out.lateral);
    const double error = angleDiff(desired, estimate.theta);
    if (turning_ && std::abs(error) < 0.03) turning_ = false;
    if (turning_ && std::abs(error) > params_.turn_in_place * 0.2) {
        const double w = std::clamp(2.0 * error, -params_.max_turn_rate, params_.max_turn_rate);
        out.w = std::abs(w) < 0.05 ? std::copysign(0.05, error) : w;
        return out;
    }
    turning_ = std::abs(error) > params_.turn_in_place; // badly off again: stop and turn
    out.v = turning_ ? 0.0 : std::min(params_.speed, std::max(0.05, out.remaining));
    out.w = std::clamp(params_.heading_gain * error, -params_.max_turn_rate, params_.max_turn_rate);
    return out;
}

} // namespace waymark
