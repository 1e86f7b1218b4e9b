#pragma once

#include "sim/scenario.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace waymark {

// A topological sweep: the scenario run at each odometry noise, `seeds` seeds from its own
// (seed, seed + 1, ...) and each rule ("fused": lengths and turns in P(o|s); "paper": types).
struct TopoSweepGrid {
    std::vector<double> noise; // the scenario's own when empty
    int seeds = 3;
    std::vector<std::string> rules{"fused"};
};

// Runs the grid and returns its report (format waymark-topo-sweep, docs/formats.md): per cell
// the runs, how many met every truth check, and the summed figures. Throws
// std::invalid_argument for a scenario that is not topological or an unknown rule.
nlohmann::ordered_json runTopoSweep(const Scenario& scenario, const TopoSweepGrid& grid,
                                    const std::function<void(const std::string&)>& progress = {});

// Returns the report as a text table, one line per cell.
std::string topoSweepTable(const nlohmann::ordered_json& report);

} // namespace waymark
