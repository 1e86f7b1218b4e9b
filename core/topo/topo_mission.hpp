#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace waymark {

// A place given the way an operator names it: `distance` m from node `node` along the branch
// toward node `toward` (names or "n<k>" labels of the topological map).
struct TopoPlace {
    std::string node, toward;
    double distance = 0.0;
    bool operator==(const TopoPlace&) const = default;
};

// A topological mission (format waymark-topo-mission, docs/formats.md): drive to
// `destination` on map `map_id`; without a destination the mission ends once the robot knows
// where it is (localisation only).
struct TopoMission {
    std::string map_id;
    std::optional<TopoPlace> destination;
    bool operator==(const TopoMission&) const = default;
};

// Parses a mission document; throws InputError naming `source` and the field.
TopoMission parseTopoMission(const nlohmann::ordered_json& j, const std::string& source);
// Returns the mission as its file object.
nlohmann::ordered_json topoMissionToJson(const TopoMission& m);
// Whether `j` claims to be a topological mission.
bool isTopoMission(const nlohmann::ordered_json& j);

} // namespace waymark
