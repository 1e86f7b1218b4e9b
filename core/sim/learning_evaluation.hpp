#pragma once

#include "sim/learning_run.hpp"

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

// Sets each map light's `truth` to the world light it was made from: the light's position
// relative to the robot, placed at the robot's true pose, lies within `maxDistance` of it.
// Evaluation only: reads ground truth.
void assignTruth(RobotMap& map, const std::vector<Pose2>& truthRows, const World& world,
                 double maxDistance = 0.5);

// Returns the learning figures of a run whose map has truth assigned.
LearningFigures evaluateLearning(const LearningRun& run);

// Returns the figures as the report's `learning` object.
nlohmann::ordered_json toJson(const LearningFigures& figures);

} // namespace waymark
