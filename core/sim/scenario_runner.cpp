#include "sim/scenario_runner.hpp"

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
    return out;
}

} // namespace waymark
