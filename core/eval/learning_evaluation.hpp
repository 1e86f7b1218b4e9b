#pragma once

#include "eval/learning_run.hpp"

#include <nlohmann/json_fwd.hpp>

namespace waymark {

// The `learning` section of the scenario report (DESIGN.md §3).
struct LearningFigures {
    double distance_m = 0;
    int light_instances = 0;
    int world_lights_passed = 0;
    int false_detections = 0;
    int missed_lights = 0;
};

// Returns the learning figures of a run whose map has truth assigned.
LearningFigures evaluateLearning(const LearningRun& run);

// Returns the figures as the report's `learning` object.
nlohmann::ordered_json toJson(const LearningFigures& figures);

} // namespace waymark
