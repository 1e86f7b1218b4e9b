#pragma once

#include "markers/marker_map.hpp"
#include "sim/scenario.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

namespace waymark {

// What a markers scenario run produced: the learned map and the report (docs/formats.md,
// "Markers scenario report").
struct MarkersRunOutput {
    MarkerMap map;
    nlohmann::ordered_json report;
};

// Progress of a long run: a short description of the step being done.
using MarkersProgressFn = std::function<void(const std::string&)>;

// Runs a markers scenario: learning at every observation point (head sweep, N images per
// code, local maps, global maps), then every task once per wear entry and run, each on its
// own seeded step model, navigating from rendered head-camera images only. Ground truth is
// read here for evaluation alone. Throws std::invalid_argument when `scenario` is not a
// markers scenario.
MarkersRunOutput runMarkersScenario(const Scenario& scenario,
                                    const MarkersProgressFn& progress = {});

// Returns the Table-I-like text summary of a markers report: one line per run (robot,
// duration, path error) and the means, per task.
std::string markersSummary(const nlohmann::ordered_json& report);

} // namespace waymark
