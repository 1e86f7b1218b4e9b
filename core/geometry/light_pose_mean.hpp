#pragma once

#include "geometry/pose2.hpp"

#include <cmath>
#include <vector>

namespace waymark {

// Returns the mean of several poses of one symmetric light: positions averaged, orientations
// averaged modulo pi (on doubled angles) into [-pi/2, pi/2). `poses` must not be empty.
inline Pose2 meanLightPose(const std::vector<Pose2>& poses) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero(), doubled = Eigen::Vector2d::Zero();
    for (const auto& p : poses) {
        sum += p.t;
        doubled += Eigen::Vector2d(std::cos(2 * p.theta), std::sin(2 * p.theta));
    }
    return Pose2(sum / static_cast<double>(poses.size()),
                 wrapHalfTurn(0.5 * std::atan2(doubled.y(), doubled.x())));
}

} // namespace waymark
