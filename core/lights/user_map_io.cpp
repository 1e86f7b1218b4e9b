// Reading and writing the user-map format (DESIGN.md §3, docs/formats.md).
#include "base/input_error.hpp"
#include "base/json_fields.hpp"
#include "base/json_file.hpp"
#include "lights/trajectory_json.hpp"
#include "lights/user_map.hpp"

#include <cmath>
#include <limits>
#include <set>

namespace waymark {
namespace {

constexpr const char* kFormat = "waymark-user-map";

double q(double v) {
    return roundMicro(v);
}

} // namespace

const char* toString(CycleKind kind) {
    return kind == CycleKind::Loop ? "loop" : "dead-end";
}

const char* toString(UserMapMethod method) {
    return method == UserMapMethod::Paper ? "eq1-2" : "least-squares";
}

std::optional<UserMapMethod> userMapMethodFromString(const std::string& name) {
    for (const auto m : {UserMapMethod::Paper, UserMapMethod::LeastSquares})
        if (name == toString(m))
            return m;
    return std::nullopt;
}

const UserLight* UserMap::findLight(const std::string& id) const {
    for (const auto& l : lights)
        if (l.id == id)
            return &l;
    return nullptr;
}

const UserLight* UserMap::lightOfInstance(const std::string& instance) const {
    for (const auto& l : lights)
        for (const auto& i : l.instances)
            if (i == instance)
                return &l;
    return nullptr;
}

nlohmann::ordered_json userMapToJson(const UserMap& map) {
    nlohmann::ordered_json j;
    j["format"] = kFormat;
    j["version"] = 1;
    j["robot_map_id"] = map.robot_map_id;
    j["method"] = toString(map.method);
    j["trajectory"] = trajectoryToJson(map.trajectory);
    auto& lights = j["lights"] = nlohmann::ordered_json::array();
    for (const auto& l : map.lights) {
        nlohmann::ordered_json o;
        o["id"] = l.id;
        putLightPose(o, l.pose);
        o["instances"] = l.instances;
        if (l.truth)
            o["truth"] = *l.truth;
        lights.push_back(std::move(o));
    }
    auto& cycles = j["cycles"] = nlohmann::ordered_json::array();
    for (const auto& c : map.cycles)
        cycles.push_back({{"from", c.from},
                          {"to", c.to},
                          {"kind", toString(c.kind)},
                          {"p", c.p},
                          {"heading_change", q(c.heading_change)},
                          {"offset_m", q(c.offset_m)}});
    return j;
}

UserMap parseUserMap(const nlohmann::ordered_json& j, const std::string& source) {
    checkFormat(j, source, kFormat, 1);
    const JsonCursor root(j, source);
    root.rejectUnknownKeys(
        {"format", "version", "robot_map_id", "method", "trajectory", "lights", "cycles"});
    UserMap map;
    map.robot_map_id = root.requireString("robot_map_id");
    if (root.has("method")) {
        const std::string name = root.requireString("method");
        const auto method = userMapMethodFromString(name);
        if (!method)
            root.failAt("method", "expected \"eq1-2\" or \"least-squares\", got \"" + name + "\"");
        map.method = *method;
    }
    for (const auto& row : root.requireArray("trajectory").items()) {
        row.expectArray();
        if (row.size() != 4)
            row.fail("expected [t, x, y, theta], got " + std::to_string(row.size()) + " values");
        map.trajectory.push_back({row.at(0).number(), Pose2(row.at(1).number(), row.at(2).number(),
                                                            row.at(3).number())});
    }
    std::set<std::string> ids, instances;
    for (const auto& item : root.requireArray("lights").items()) {
        item.expectObject();
        item.rejectUnknownKeys({"id", "x", "y", "theta", "instances", "truth"});
        UserLight l;
        l.id = item.requireNonEmptyString("id");
        if (!ids.insert(l.id).second)
            item.failAt("id", "duplicate light id \"" + l.id + "\"");
        l.pose =
            Pose2(item.requireNumber("x"), item.requireNumber("y"), item.requireNumber("theta"));
        const JsonCursor inst = item.requireArray("instances");
        if (inst.size() == 0)
            inst.fail("a user light needs at least one robot-map instance");
        for (const auto& i : inst.items()) {
            const std::string id = i.string();
            if (!instances.insert(id).second)
                i.fail("robot-map light \"" + id + "\" belongs to two user lights");
            l.instances.push_back(id);
        }
        if (item.has("truth") && !item.child("truth").value().is_null())
            l.truth = item.requireString("truth");
        map.lights.push_back(std::move(l));
    }
    if (auto cycles = root.optionalArray("cycles")) {
        for (const auto& item : cycles->items()) {
            item.expectObject();
            item.rejectUnknownKeys({"from", "to", "kind", "p", "heading_change", "offset_m"});
            ClosedCycle c;
            c.from = item.requireNonEmptyString("from");
            c.to = item.requireNonEmptyString("to");
            const std::string kind = item.requireString("kind");
            if (kind == "loop")
                c.kind = CycleKind::Loop;
            else if (kind == "dead-end")
                c.kind = CycleKind::DeadEnd;
            else
                item.failAt("kind", "expected \"loop\" or \"dead-end\", got \"" + kind + "\"");
            c.p = item.optionalIntegerIn("p", 0, std::numeric_limits<int>::min(),
                                         std::numeric_limits<int>::max());
            c.heading_change = item.optionalNumber("heading_change", 0.0);
            c.offset_m = item.optionalNonNegative("offset_m", 0.0);
            map.cycles.push_back(c);
        }
    }
    return map;
}

UserMap loadUserMap(const std::string& path) {
    return parseUserMap(readOrderedJsonFile(path), path);
}

void saveUserMap(const UserMap& map, const std::string& path) {
    writeJsonFileAtomic(path, userMapToJson(map));
}

} // namespace waymark
