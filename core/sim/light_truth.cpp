#include "sim/light_truth.hpp"

#include <limits>

namespace waymark {

void assignTruth(RobotMap& map, const std::vector<Pose2>& truthRows, const World& world,
                 double maxDistance) {
    for (auto& light : map.lights) {
        light.truth.reset();
        if (light.index >= map.trajectory.size() || light.index >= truthRows.size())
            continue;
        const Eigen::Vector2d rel = map.trajectory[light.index].pose.inverse() * light.pose.t;
        const Eigen::Vector2d truePos = truthRows[light.index] * rel;
        double best = std::numeric_limits<double>::infinity();
        for (const auto& w : world.lights) {
            const double d = (Eigen::Vector2d(w.x, w.y) - truePos).norm();
            if (d < best && d <= maxDistance)
                best = d, light.truth = w.id;
        }
    }
    map.map_id = computeMapId(map); // truth is part of the content
}

} // namespace waymark
