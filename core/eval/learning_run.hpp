#pragma once

#include "lights/robot_map_builder.hpp"
#include "lights/user_map_builder.hpp"
#include "sim/ceiling_camera.hpp"
#include "sim/scenario.hpp"

#include <functional>
#include <set>
#include <string>
#include <vector>

namespace waymark {

// How the simulator steps time and which camera it uses.
struct SimulationSettings {
    double dt = 0.05;           // control and odometry period, s
    double camera_period = 0.2; // one ceiling image every this many seconds
    CeilingCameraSpec camera;
    RobotMapBuilderParams builder;
    bool odometry_baseline =
        true; // also drive each route on odometry alone (the report's baseline)
    UserMapMethod user_map_method = kDefaultUserMapMethod; // the user map routes are drawn on
};

// Called with the fraction done (0..1) and a short description.
using ProgressFn = std::function<void(double fraction, const std::string& what)>;

// What a simulated learning drive produced: the robot map, plus ground truth kept apart for
// evaluation (the true pose of every trajectory row, the world lights the camera passed).
struct LearningRun {
    RobotMap map;
    std::vector<std::string> walk; // the tour expanded into corridor nodes
    std::vector<Pose2> truth_rows; // true pose per map trajectory row (evaluation only)
    std::set<std::string> world_lights_passed;
    double distance_m = 0.0; // true distance driven
    double duration_s = 0.0;
};

// Drives the scenario's learning tour in simulation and builds the robot map from odometry and
// rendered ceiling images, labelling crossings as the operator would. Throws std::runtime_error
// when learning fails (e.g. the camera could not be calibrated).
LearningRun runLearningSimulation(const Scenario& scenario, const SimulationSettings& settings = {},
                                  const ProgressFn& progress = {});

} // namespace waymark
