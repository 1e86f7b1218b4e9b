#include "sim/local_pose_error.hpp"

#include <limits>

namespace waymark {

std::optional<double> localPoseError(const Pose2& estimate, const Pose2& truth, const RobotMap& map,
                                     const World& world, const RobotMapLight* through) {
    const RobotMapLight* nearest = nullptr;
    const WorldLight* light = nullptr;
    if (through && through->truth)
        for (const auto& w : world.lights)
            if (w.id == *through->truth)
                nearest = through, light = &w;
    double best = nearest ? -1.0 : std::numeric_limits<double>::infinity();
    for (const auto& record : map.lights) {
        if (!record.truth)
            continue;
        const double d = (record.pose.t - estimate.t).squaredNorm();
        if (d >= best)
            continue;
        for (const auto& w : world.lights)
            if (w.id == *record.truth) {
                best = d, nearest = &record, light = &w;
                break;
            }
    }
    if (!nearest)
        return std::nullopt;
    // Rotation from the map's frame to the world's near this record, known modulo pi from the
    // two tube orientations; the heading difference of truth and estimate picks the turn.
    const double turn =
        resolveHalfTurn(light->theta - nearest->pose.theta, truth.theta - estimate.theta);
    const Eigen::Vector2d implied = Eigen::Vector2d(light->x, light->y) +
                                    Eigen::Rotation2Dd(turn) * (estimate.t - nearest->pose.t);
    return (implied - truth.t).norm();
}

} // namespace waymark
