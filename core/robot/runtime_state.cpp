#include "robot/runtime_state.hpp"

#include "base/input_error.hpp"
#include "base/json_file.hpp"
#include "robot/robot_runtime.hpp"

#include <algorithm>

namespace waymark {

namespace {
constexpr const char* kFormat = "waymark-robot-state";
constexpr int kVersion = 1;
// The three map members of map.get, in its order.
constexpr const char* kMapKeys[] = {"map", "marker_map", "topo_map"};
} // namespace

nlohmann::ordered_json robotStateToJson(const RobotRuntime& runtime) {
    nlohmann::ordered_json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    const auto reply = runtime.mapReply();
    j["modality"] = reply ? runtime.currentModality() : std::string();
    j["next_mission"] = runtime.nextMissionNumber();
    nlohmann::ordered_json map = nlohmann::ordered_json::object();
    if (reply) {
        map["map"] = reply->map;
        map["marker_map"] = reply->marker_map;
        map["topo_map"] = reply->topo_map;
    }
    j["map"] = reply ? map : nlohmann::ordered_json();
    nlohmann::ordered_json missions = nlohmann::ordered_json::array();
    for (const std::string& id : runtime.missionIds()) {
        std::string text;
        if (runtime.missionText(id, text))
            continue; // listed but not readable: cannot happen, and nothing to keep
        missions.push_back({{"id", id}, {"mission", parseOrderedJsonText(text, id)}});
    }
    j["missions"] = std::move(missions);
    return j;
}

void restoreRobotState(RobotRuntime& runtime, const nlohmann::ordered_json& state,
                       const std::string& source) {
    checkFormat(state, source, kFormat, kVersion);
    const auto field = [&](const char* name) -> const nlohmann::ordered_json& {
        if (!state.contains(name))
            throw InputError(source, std::string("/") + name, "missing");
        return state[name];
    };
    // Unknown keys are errors (docs/formats.md): a misspelt key would lose what it holds.
    const auto onlyKeys = [&](const nlohmann::ordered_json& obj, const std::string& at,
                              std::initializer_list<const char*> keys) {
        for (const auto& item : obj.items()) {
            const std::string& key = item.key();
            if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
                throw InputError(source, at + "/" + key, "unknown key");
        }
    };
    onlyKeys(state, "", {"format", "version", "modality", "next_mission", "map", "missions"});
    const auto& modality = field("modality");
    const auto& map = field("map");
    const auto& missions = field("missions");
    const auto& next = field("next_mission");
    if (!modality.is_string())
        throw InputError(source, "/modality", "expected a string");
    if (!next.is_number_integer() || next.get<long long>() < 1)
        throw InputError(source, "/next_mission", "expected an integer >= 1");
    if (!missions.is_array())
        throw InputError(source, "/missions", "expected an array");
    runtime.restoreNextMissionNumber(
        static_cast<int>(std::min<long long>(next.get<long long>(), 1 << 30)));
    if (modality.get<std::string>().empty()) {
        if (!map.is_null() || !missions.empty())
            throw InputError(source, "/map", "a map or missions without a modality");
        return;
    }
    if (!map.is_object())
        throw InputError(source, "/map", "expected an object");
    onlyKeys(map, "/map", {"map", "marker_map", "topo_map"});
    protocol::MapGetReply reply;
    nlohmann::ordered_json* members[] = {&reply.map, &reply.marker_map, &reply.topo_map};
    for (int k = 0; k < 3; ++k)
        if (map.contains(kMapKeys[k]))
            *members[k] = map[kMapKeys[k]];
    if (!runtime.findModality(modality.get<std::string>()))
        throw InputError(source, "/modality",
                         "no modality named \"" + modality.get<std::string>() + "\"");
    try {
        runtime.restoreMap(modality.get<std::string>(), reply);
    } catch (const InputError& e) {
        // The map's own pointer, below the member of /map that holds it.
        std::string member = "/map";
        for (int k = 0; k < 3; ++k)
            if (!members[k]->is_null())
                member += std::string("/") + kMapKeys[k];
        throw InputError(source, member + e.pointer(), e.problem(), e.line(), e.column());
    }
    for (size_t i = 0; i < missions.size(); ++i) {
        const auto& m = missions[i];
        const std::string at = "/missions/" + std::to_string(i);
        if (!m.is_object() || !m.contains("id") || !m["id"].is_string() || !m.contains("mission"))
            throw InputError(source, at, "expected {\"id\": \"m<N>\", \"mission\": {...}}");
        onlyKeys(m, at, {"id", "mission"});
        try {
            runtime.restoreMission(m["id"].get<std::string>(), m["mission"]);
        } catch (const InputError& e) {
            throw InputError(source, at, e.problem());
        }
    }
}

} // namespace waymark
