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
    if (precise_ && !turning_ && out.remaining < params_.capture_distance) {
        // Final approach to a waypoint: aim at the point itself, so that a correction seen just
        // before it (moving the estimate sideways or past it) is still driven out.
        const Eigen::Vector2d toGoal = from_ + dir_ * length_ - estimate.t;
        const double dist = toGoal.norm();
        if (dist <= params_.arrive_tolerance) {
            out.arrived = true;
            return out;
        }
        double bearing = std::atan2(toGoal.y(), toGoal.x());
        const bool backwards = std::abs(angleDiff(bearing, estimate.theta)) > kPi / 2;
        if (backwards)
            bearing = wrapAngle(bearing + kPi); // back up rather than turn round
        const double error = angleDiff(bearing, estimate.theta);
        // Within a few centimetres the bearing is noise: creep straight along the heading.
        const double w = dist < 0.1 ? 0.0
                                    : std::clamp(params_.heading_gain * error,
                                                 -params_.max_turn_rate, params_.max_turn_rate);
        const double v =
            std::abs(error) > 0.5 && dist >= 0.1 ? 0.0 : std::min(params_.reverse_speed, dist);
        out.v = backwards ? -v : v;
        out.w = w;
        // Along the heading the distance left is what can still be closed.
        const double along =
            toGoal.dot(Eigen::Vector2d(std::cos(estimate.theta), std::sin(estimate.theta)));
        if (dist < 0.1 && std::abs(along) <= params_.arrive_tolerance)
            out.arrived = true;
        return out;
    }
    if (out.remaining <= params_.arrive_tolerance) {
        out.arrived = true;
        return out;
    }
    const double desired = lineHeading - std::atan(params_.lateral_gain * out.lateral);
    const double error = angleDiff(desired, estimate.theta);
    if (turning_ && std::abs(error) < 0.03)
        turning_ = false;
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
