#pragma once

#include "sim/learning_evaluation.hpp"
#include "sim/learning_run.hpp"

#include <nlohmann/json.hpp>

namespace waymark {

// Everything a scenario run produced: the report of DESIGN.md §3 and the learned map.
struct ScenarioOutcome {
    nlohmann::ordered_json report;
    LearningRun learning;
    LearningFigures learning_figures;
};

// Runs a scenario in simulation (learning so far) and evaluates it against ground truth.
ScenarioOutcome runScenario(const Scenario& scenario, const SimulationSettings& settings = {},
                            const ProgressFn& progress = {});

} // namespace waymark
