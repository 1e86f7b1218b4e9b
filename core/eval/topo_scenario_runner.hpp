#pragma once

#include "sim/scenario.hpp"
#include "topo/topo_map.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

namespace waymark {

// What a topological scenario run produced: the learned map and the report (docs/formats.md,
// "Topological scenario report").
struct TopoRunOutput {
    TopoMap map;
    std::string map_id;
    nlohmann::ordered_json report;
};

// Runs a topological scenario on RobotRuntime + SimBackend as the daemon would: exploration
// (learn.start topo) until every corridor is explored or the distance limit, then each
// kidnapped start (carried there, a localisation mission) and each task (carried to `from`, a
// mission to the place). Ground truth is read here for evaluation only. Throws
// std::invalid_argument when `scenario` is not topological.
TopoRunOutput runTopoScenario(const Scenario& scenario,
                              const std::function<void(const std::string&)>& progress = {});

} // namespace waymark
