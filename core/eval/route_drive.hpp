#pragma once

#include "eval/learning_run.hpp"
#include "lights/robot_map.hpp"
#include "route/route.hpp"
#include "sim/scenario.hpp"

#include <set>

#include <nlohmann/json.hpp>

namespace waymark {

// How one simulated drive of a mission went, measured against ground truth.
struct RouteDriveResult {
    bool reached = false;  // the mission finished and the robot stands within 0.5 m of the goal
    std::string end_state; // done, failed, aborted or timeout
    double arrival_error_m = 0.0;      // true final position to the goal in the world
    double max_waypoint_error_m = 0.0; // worst true distance to a waypoint as it was reached
    int corrections = 0;               // light corrections fused
    double duration_s = 0.0;           // robot time from start to the end
    int wrong_corrections = 0; // corrections from a record of another world light than the one seen
    int rejected = 0;          // lights seen but refused (outside the gate, ambiguous)
    int passed_unseen = 0;     // landmarks left behind without a correction
    // The navigation trace with ground truth beside it: per event the record's world light and
    // the world light actually under the camera (report `routes[].events`).
    nlohmann::ordered_json events = nlohmann::ordered_json::array();
};

// Drives `mission` with a fresh simulated robot of the scenario on `map`: the robot is put at the
// route's first via item facing the second, its estimate set to the mission's first point, the
// mission uploaded and run to its end (with or without light corrections), with the world
// lights in `darkLights` switched off.
RouteDriveResult driveMissionInSimulation(const Scenario& scenario, const RobotMap& map,
                                          const Mission& mission, const ScenarioRoute& route,
                                          bool corrections, unsigned seed,
                                          const std::set<std::string>& darkLights,
                                          const SimulationSettings& settings = {});

} // namespace waymark
