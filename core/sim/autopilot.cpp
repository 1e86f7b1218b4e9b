#include "sim/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace waymark {

Pose2 walkStartPose(const World& world, const std::vector<std::string>& walk) {
    if (walk.size() < 2)
        throw std::invalid_argument("a walk needs at least two nodes");
    const Eigen::Vector2d a = world.nodes.at(walk[0]);
    const Eigen::Vector2d d = world.nodes.at(walk[1]) - a;
    return {a, std::atan2(d.y(), d.x())};
}

Autopilot::Autopilot(const World& world, std::vector<std::string> walk, AutopilotParams params)
    : world_(world), walk_(std::move(walk)), params_(params) {
    if (walk_.empty())
        throw std::invalid_argument("empty walk");
    arrival_ = walk_.front();
}

std::optional<std::string> Autopilot::takeArrival() {
    auto a = std::move(arrival_);
    arrival_.reset();
    return a;
}

DriveCommand Autopilot::update(const Pose2& pose) {
    if (done())
        return {};
    const Eigen::Vector2d a = world_.nodes.at(walk_[leg_]);
    const Eigen::Vector2d b = world_.nodes.at(walk_[leg_ + 1]);
    const Eigen::Vector2d dir = (b - a).normalized();
    const double heading = std::atan2(dir.y(), dir.x());
    const double headingError = angleDiff(heading, pose.theta);

    if (turning_) {
        if (std::abs(headingError) < params_.aligned_tolerance) {
            turning_ = false;
        } else {
            const double w =
                std::clamp(2.0 * headingError, -params_.max_turn_rate, params_.max_turn_rate);
            // Never creep slower than a tenth of the maximum rate: the turn must finish.
            const double minRate = 0.1 * params_.max_turn_rate;
            return {0.0, std::abs(w) < minRate ? std::copysign(minRate, headingError) : w};
        }
    }

    const Eigen::Vector2d rel = pose.t - a;
    const double along = rel.dot(dir);
    const double lateral = dir.x() * rel.y() - dir.y() * rel.x(); // left of the line is positive
    const double remaining = (b - a).norm() - along;
    if (remaining <= 0.005) {
        ++leg_;
        turning_ = true;
        arrival_ = walk_[leg_];
        return update(pose);
    }
    // Slow down over the last half metre so the robot stops on the node.
    const double v = std::min(params_.speed, std::max(0.05, remaining * 1.0));
    const double w = std::clamp(params_.heading_gain * headingError -
                                    params_.lateral_gain * lateral * params_.heading_gain,
                                -params_.max_turn_rate, params_.max_turn_rate);
    return {v, w};
}

} // namespace waymark
