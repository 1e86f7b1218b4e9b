#pragma once

#include "eval/learning_evaluation.hpp"
#include "eval/learning_run.hpp"
#include "eval/route_drive.hpp"
#include "eval/user_map_evaluation.hpp"
#include "lights/user_map.hpp"
#include "route/route.hpp"

#include <nlohmann/json.hpp>

namespace waymark {

// One scenario route after conversion.
struct ConvertedRoute {
    Route route;
    Mission mission;
    RouteDriveResult with, without; // driven with light corrections, and on odometry only
};

// Everything a scenario run produced: the report of DESIGN.md §3 and the maps.
struct ScenarioOutcome {
    nlohmann::ordered_json report;
    LearningRun learning;
    LearningFigures learning_figures;
    UserMap user_map;
    UserMapFigures user_map_figures;
    double paper_rms_error_m = 0.0; // the eq. 1-2 user map's rms, beside the chosen one's
    std::vector<ConvertedRoute> routes;
};

// Returns a route's entry of the report's `routes` section; figures the run could not measure
// (`measured` false for each of odometry-only / waypoint errors / duration) are null.
nlohmann::ordered_json routeReport(const std::string& name, const ConvertedRoute& route,
                                   bool withOdometryOnly = true, bool withTimings = true);

// Runs a scenario in simulation — learning, loop closing from the crossing labels, route
// conversion — and evaluates it against ground truth.
ScenarioOutcome runScenario(const Scenario& scenario, const SimulationSettings& settings = {},
                            const ProgressFn& progress = {});

} // namespace waymark
