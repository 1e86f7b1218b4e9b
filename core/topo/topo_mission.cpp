#include "topo/topo_mission.hpp"

#include "base/json_fields.hpp"
#include "base/json_file.hpp"

namespace waymark {
namespace {
constexpr const char* kFormat = "waymark-topo-mission";
constexpr int kVersion = 1;
} // namespace

bool isTopoMission(const nlohmann::ordered_json& j) {
    return j.is_object() && j.contains("format") && j["format"] == kFormat;
}

TopoMission parseTopoMission(const nlohmann::ordered_json& j, const std::string& source) {
    checkFormat(j, source, kFormat, kVersion);
    const JsonCursor root(j, source);
    root.rejectUnknownKeys({"format", "version", "map_id", "destination", "report"});
    TopoMission m;
    m.map_id = root.requireNonEmptyString("map_id");
    if (const auto d = root.optionalObject("destination")) {
        d->rejectUnknownKeys({"node", "toward", "distance"});
        TopoPlace p;
        p.node = d->requireNonEmptyString("node");
        p.toward = d->requireNonEmptyString("toward");
        p.distance = d->requireNonNegative("distance");
        m.destination = p;
    }
    return m;
}

nlohmann::ordered_json topoMissionToJson(const TopoMission& m) {
    nlohmann::ordered_json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["map_id"] = m.map_id;
    if (m.destination)
        j["destination"] = {{"node", m.destination->node},
                            {"toward", m.destination->toward},
                            {"distance", m.destination->distance}};
    return j;
}

} // namespace waymark
