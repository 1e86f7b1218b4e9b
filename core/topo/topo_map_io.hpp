#pragma once

#include "topo/topo_map.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace waymark {

// Returns the map as a waymark-topo-map file object (docs/formats.md): nodes with their
// names, ports and sketch positions, branches with both ends and their measured lengths.
nlohmann::ordered_json topoMapToJson(const TopoMap& map, const std::string& mapId);

// Parses a waymark-topo-map object; `mapId` receives its id. Throws InputError naming
// `source` and the field (a port naming a missing branch, a branch end that its node does
// not list, ...).
TopoMap parseTopoMap(const nlohmann::ordered_json& j, const std::string& source,
                     std::string& mapId);

} // namespace waymark
