#include "markers/marker_mission.hpp"

#include "base/json_fields.hpp"
#include "base/json_file.hpp"

#include <cmath>
#include <limits>

namespace waymark {

nlohmann::ordered_json markerMissionToJson(const MarkerMission& m) {
    nlohmann::ordered_json j;
    j["format"] = kMarkerMissionFormat;
    j["version"] = 1;
    if (!m.name.empty())
        j["name"] = m.name;
    j["global_map"] = m.global_map;
    j["destination"] = {m.destination.x(), m.destination.y()};
    return j;
}

MarkerMission parseMarkerMission(const nlohmann::ordered_json& j, const std::string& source) {
    checkFormat(j, source, kMarkerMissionFormat, 1);
    const JsonCursor root(j, source);
    root.rejectUnknownKeys({"format", "version", "name", "global_map", "destination"});
    MarkerMission m;
    m.name = root.optionalString("name", "");
    const JsonCursor g = root.child("global_map");
    const std::int64_t id = g.integer();
    if (id < 0 || id > std::numeric_limits<int>::max())
        g.fail("expected a global map id >= 0, got " + g.value().dump());
    m.global_map = static_cast<int>(id);
    const JsonCursor d = root.requireArray("destination");
    if (d.size() != 2)
        d.fail("expected [x, y], got " + std::to_string(d.size()) + " numbers");
    m.destination = {d.at(0).number(), d.at(1).number()};
    return m;
}

} // namespace waymark
