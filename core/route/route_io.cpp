// Reading and writing routes and missions (DESIGN.md §3, docs/formats.md).
#include "base/input_error.hpp"
#include "base/json_fields.hpp"
#include "base/json_file.hpp"
#include "route/route.hpp"

#include <cmath>
#include <limits>

namespace waymark {
namespace {

double q(double v) {
    return std::round(v * 1e6) / 1e6;
}

Eigen::Vector2d readPair(const JsonCursor& c) {
    c.expectArray();
    if (c.size() != 2)
        c.fail("expected [x, y], got " + std::to_string(c.size()) + " values");
    return {c.at(0).number(), c.at(1).number()};
}

} // namespace

std::pair<int, int> Mission::counts() const {
    int segments = 0, jumps = 0;
    for (const auto& s : steps)
        (std::holds_alternative<SegmentStep>(s) ? segments : jumps)++;
    return {segments, jumps};
}

double Mission::length() const {
    double l = 0;
    for (const auto& s : steps)
        if (const auto* seg = std::get_if<SegmentStep>(&s))
            l += (seg->to - seg->from).norm();
    return l;
}

nlohmann::ordered_json routeToJson(const Route& route) {
    nlohmann::ordered_json j;
    j["format"] = "waymark-route";
    j["version"] = 1;
    j["name"] = route.name;
    auto& w = j["waypoints"] = nlohmann::ordered_json::array();
    for (const auto& p : route.waypoints)
        w.push_back({{"light", p.light},
                     {"instance", p.instance ? nlohmann::ordered_json(*p.instance) : nullptr},
                     {"offset", {q(p.offset.x()), q(p.offset.y())}}});
    return j;
}

Route parseRoute(const nlohmann::ordered_json& j, const std::string& source) {
    checkFormat(j, source, "waymark-route", 1);
    const JsonCursor root(j, source);
    root.rejectUnknownKeys({"format", "version", "name", "waypoints"});
    Route r;
    r.name = root.requireString("name");
    for (const auto& item : root.requireArray("waypoints").items()) {
        item.expectObject();
        item.rejectUnknownKeys({"light", "instance", "offset"});
        Waypoint w;
        w.light = item.requireNonEmptyString("light");
        if (item.has("instance") && !item.child("instance").value().is_null())
            w.instance = item.requireNonEmptyString("instance");
        if (item.has("offset"))
            w.offset = readPair(item.child("offset"));
        r.waypoints.push_back(std::move(w));
    }
    return r;
}

Route loadRoute(const std::string& path) {
    return parseRoute(readOrderedJsonFile(path), path);
}

nlohmann::ordered_json missionToJson(const Mission& m) {
    nlohmann::ordered_json j;
    j["format"] = kMissionFormat;
    j["version"] = 1;
    j["map_id"] = m.map_id;
    j["name"] = m.name;
    auto& steps = j["steps"] = nlohmann::ordered_json::array();
    for (const auto& s : m.steps) {
        if (const auto* seg = std::get_if<SegmentStep>(&s)) {
            nlohmann::ordered_json o{{"kind", "segment"},
                                     {"from", {q(seg->from.x()), q(seg->from.y())}},
                                     {"to", {q(seg->to.x()), q(seg->to.y())}}};
            if (seg->waypoint)
                o["waypoint"] = *seg->waypoint;
            if (!seg->lights.empty())
                o["lights"] = seg->lights;
            steps.push_back(std::move(o));
        } else {
            const auto& jump = std::get<JumpStep>(s);
            nlohmann::ordered_json o{
                {"kind", "jump"}, {"from_light", jump.from_light}, {"to_light", jump.to_light}};
            // Unknown (NaN) stays absent: nlohmann would write NaN as null (found by fuzzing).
            if (std::isfinite(jump.rotation))
                o["rotation"] = q(jump.rotation);
            steps.push_back(std::move(o));
        }
    }
    return j;
}

Mission parseMission(const nlohmann::ordered_json& j, const std::string& source) {
    checkFormat(j, source, kMissionFormat, 1);
    const JsonCursor root(j, source);
    root.rejectUnknownKeys({"format", "version", "map_id", "name", "steps", "report"});
    // The converter's advice to the operator (route health); nothing the robot drives by, so
    // its content is not read, and a newer converter may add to it.
    if (root.has("report"))
        root.child("report").expectObject();
    Mission m;
    m.map_id = root.requireNonEmptyString("map_id");
    m.name = root.optionalString("name", "");
    const JsonCursor steps = root.requireArray("steps");
    if (steps.size() == 0)
        steps.fail("a mission needs at least one step");
    for (const auto& item : steps.items()) {
        item.expectObject();
        const std::string kind = item.requireString("kind");
        if (kind == "segment") {
            item.rejectUnknownKeys({"kind", "from", "to", "waypoint", "lights"});
            SegmentStep seg{
                readPair(item.child("from")), readPair(item.child("to")), std::nullopt, {}};
            if (const auto lights = item.optionalArray("lights"))
                for (const auto& l : lights->items())
                    seg.lights.push_back(l.string());
            if (item.has("waypoint")) {
                seg.waypoint =
                    item.requireIntegerIn("waypoint", 0, std::numeric_limits<int>::max());
            }
            m.steps.push_back(seg);
        } else if (kind == "jump") {
            item.rejectUnknownKeys({"kind", "from_light", "to_light", "rotation"});
            m.steps.push_back(JumpStep{item.requireNonEmptyString("from_light"),
                                       item.requireNonEmptyString("to_light"),
                                       item.optionalNumber("rotation", NAN)});
        } else {
            item.failAt("kind", "expected \"segment\" or \"jump\", got \"" + kind + "\"");
        }
    }
    return m;
}

Mission loadMission(const std::string& path) {
    return parseMission(readOrderedJsonFile(path), path);
}

} // namespace waymark
