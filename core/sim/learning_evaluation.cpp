#include "sim/learning_evaluation.hpp"

#include <nlohmann/json.hpp>

#include <limits>
#include <set>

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

LearningFigures evaluateLearning(const LearningRun& run) {
    LearningFigures f;
    f.distance_m = run.distance_m;
    f.light_instances = static_cast<int>(run.map.lights.size());
    f.world_lights_passed = static_cast<int>(run.world_lights_passed.size());
    std::set<std::string> detected;
    for (const auto& l : run.map.lights) {
        if (l.truth)
            detected.insert(*l.truth);
        else
            ++f.false_detections;
    }
    for (const auto& id : run.world_lights_passed)
        if (!detected.count(id))
            ++f.missed_lights;
    return f;
}

nlohmann::ordered_json toJson(const LearningFigures& f) {
    return nlohmann::ordered_json{{"distance_m", f.distance_m},
                                  {"light_instances", f.light_instances},
                                  {"world_lights_passed", f.world_lights_passed},
                                  {"false_detections", f.false_detections},
                                  {"missed_lights", f.missed_lights}};
}

} // namespace waymark
