#include "sim/scenario_runner.hpp"

#include "lights/loop_closing.hpp"
#include "route/route_conversion.hpp"
#include "sim/route_from_via.hpp"

#include <chrono>
#include <stdexcept>

namespace waymark {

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

    const auto t0 = std::chrono::steady_clock::now();
    out.user_map = closeLoops(out.learning.map, cyclesFromCrossings(out.learning.map));
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.user_map_figures = evaluateUserMap(out.user_map, scenario.world, ms);
    out.report["user_map"] = toJson(out.user_map_figures);

    auto& routes = out.report["routes"] = nlohmann::ordered_json::array();
    for (const auto& sr : scenario.routes) {
        ConvertedRoute cr;
        cr.route = routeFromVia(sr, scenario.world, out.learning.map, out.user_map,
                                out.learning.truth_rows);
        cr.mission = convertRoute(cr.route, out.learning.map, out.user_map);
        const auto [segments, jumps] = cr.mission.counts();
        routes.push_back({{"name", sr.name},
                          {"segments", segments},
                          {"jumps", jumps},
                          {"length_m", cr.mission.length()}});
        out.routes.push_back(std::move(cr));
    }
    return out;
}

} // namespace waymark
