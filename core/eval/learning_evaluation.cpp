#include "eval/learning_evaluation.hpp"

#include <nlohmann/json.hpp>

#include <limits>
#include <set>

namespace waymark {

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
