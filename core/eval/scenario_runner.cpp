#include "eval/scenario_runner.hpp"
#include "sim/light_truth.hpp"

#include "eval/route_drive.hpp"
#include "eval/route_from_via.hpp"
#include "lights/user_map_builder.hpp"
#include "route/route_conversion.hpp"
#include "sim/light_faults.hpp"

#include <chrono>
#include <stdexcept>

namespace waymark {

nlohmann::ordered_json routeReport(const std::string& name, const ConvertedRoute& cr,
                                   bool withOdometryOnly, bool withTimings) {
    const auto [segments, jumps] = cr.mission.counts();
    using json = nlohmann::ordered_json;
    return {
        {"name", name},
        {"segments", segments},
        {"jumps", jumps},
        {"length_m", cr.mission.length()},
        {"reached", cr.with.reached},
        {"arrival_error_m", cr.with.arrival_error_m},
        {"max_waypoint_error_m", withTimings ? json(cr.with.max_waypoint_error_m) : json(nullptr)},
        {"corrections", cr.with.corrections},
        {"odometry_only_arrival_error_m",
         withOdometryOnly ? json(cr.without.arrival_error_m) : json(nullptr)},
        {"duration_s", withTimings ? json(cr.with.duration_s) : json(nullptr)},
        {"end_state", cr.with.end_state},
        {"wrong_corrections", cr.with.wrong_corrections},
        {"rejected_lights", cr.with.rejected},
        {"passed_unseen", cr.with.passed_unseen},
        {"events", cr.with.events}};
}

ScenarioOutcome runScenario(const Scenario& scenario, const SimulationSettings& settings,
                            const ProgressFn& progress) {
    if (scenario.modality != "lights")
        throw std::runtime_error("modality \"" + scenario.modality +
                                 "\" is not supported by this version (only \"lights\")");
    ScenarioOutcome out;
    out.learning = runLearningSimulation(scenario, settings, progress);
    assignTruth(out.learning.map, out.learning.truth_rows, scenario.world);
    out.learning_figures = evaluateLearning(out.learning);
    out.report["scenario"] = scenario.name;
    out.report["modality"] = scenario.modality;
    out.report["learning"] = toJson(out.learning_figures);

    // Both methods, side by side in the report; routes are drawn on the chosen one.
    const auto t0 = std::chrono::steady_clock::now();
    const UserMap paper = closeLoops(out.learning.map, cyclesFromCrossings(out.learning.map));
    const auto t1 = std::chrono::steady_clock::now();
    const UserMap squares = leastSquaresUserMap(out.learning.map, paper);
    const auto t2 = std::chrono::steady_clock::now();
    const double paperMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
    const double squaresMs = paperMs + std::chrono::duration<double, std::milli>(t2 - t1).count();
    const UserMapFigures paperFigures = evaluateUserMap(
        paper, scenario.world, paperMs, &out.learning.map, &out.learning.truth_rows);
    const UserMapFigures squaresFigures = evaluateUserMap(
        squares, scenario.world, squaresMs, &out.learning.map, &out.learning.truth_rows);
    const bool usePaper = settings.user_map_method == UserMapMethod::Paper;
    out.user_map = usePaper ? paper : squares;
    out.user_map_figures = usePaper ? paperFigures : squaresFigures;
    out.paper_rms_error_m = paperFigures.rms_error_m;
    out.report["user_map"] = toJson(out.user_map_figures);
    out.report["user_map"]["method"] = toString(out.user_map.method);
    out.report["user_map"]["methods"] = {{toString(UserMapMethod::Paper),
                                          {{"rms_error_m", paperFigures.rms_error_m},
                                           {"time_ms", paperFigures.time_ms},
                                           {"wrong_half_turns", paperFigures.wrong_half_turns}}},
                                         {toString(UserMapMethod::LeastSquares),
                                          {{"rms_error_m", squaresFigures.rms_error_m},
                                           {"time_ms", squaresFigures.time_ms},
                                           {"wrong_half_turns", squaresFigures.wrong_half_turns}}}};

    const std::set<std::string> dark = darkLights(scenario.world, scenario.faults, scenario.seed);
    out.report["lights_off"] = dark;
    auto& routes = out.report["routes"] = nlohmann::ordered_json::array();
    for (const auto& sr : scenario.routes) {
        ConvertedRoute cr;
        cr.route = routeFromVia(sr, scenario.world, out.learning.map, out.user_map,
                                out.learning.truth_rows);
        cr.mission = convertRoute(cr.route, out.learning.map, out.user_map);
        const unsigned seed = scenario.seed + 1000u * static_cast<unsigned>(routes.size() + 1);
        if (progress)
            progress(0.0, "route \"" + sr.name + "\": driving");
        cr.with = driveMissionInSimulation(scenario, out.learning.map, cr.mission, sr, true, seed,
                                           dark, settings);
        if (settings.odometry_baseline) {
            if (progress)
                progress(0.5, "route \"" + sr.name + "\": driving on odometry only");
            cr.without = driveMissionInSimulation(scenario, out.learning.map, cr.mission, sr, false,
                                                  seed, dark, settings);
        }
        routes.push_back(routeReport(sr.name, cr, settings.odometry_baseline));
        out.routes.push_back(std::move(cr));
    }
    return out;
}

} // namespace waymark
