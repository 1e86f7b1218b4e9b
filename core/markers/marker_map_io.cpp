// Reading and writing the marker-map format (docs/formats.md, "Marker map").
#include "markers/marker_map_io.hpp"

#include "base/input_error.hpp"
#include "base/json_fields.hpp"
#include "base/json_file.hpp"
#include "markers/global_map.hpp"

#include <cmath>
#include <limits>
#include <set>

namespace waymark {
namespace {

constexpr const char* kFormat = "waymark-marker-map";

// The smallest code side a map holds, in metres.
constexpr double kMinCodeSize_m = 0.001;

// A micrometre / microradian: compact files, and a map read back writes the same text.
double q(double v) {
    return std::round(v * 1e6) / 1e6;
}

nlohmann::ordered_json codeJson(const MappedCode& c) {
    return {{"label", c.label},
            {"x", q(c.pose.x())},
            {"y", q(c.pose.y())},
            {"yaw", q(c.pose.theta)},
            {"z", q(c.height_m)},
            {"size", q(c.size_m)},
            {"corner_sd_px", q(c.corner_sd_px)},
            {"samples", c.samples}};
}

nlohmann::ordered_json annotationsJson(const std::vector<Annotation>& list) {
    auto out = nlohmann::ordered_json::array();
    for (const auto& a : list)
        out.push_back({{"text", a.text}, {"x", q(a.position.x())}, {"y", q(a.position.y())}});
    return out;
}

MappedCode parseCode(const JsonCursor& item) {
    item.expectObject();
    item.rejectUnknownKeys({"label", "x", "y", "yaw", "z", "size", "corner_sd_px", "samples"});
    MappedCode c;
    c.label = item.requireNonEmptyString("label");
    // Angles are kept as written (not wrapped) so that a map read back writes the same text.
    c.pose = Pose2(item.requireNumber("x"), item.requireNumber("y"), item.requireNumber("yaw"));
    c.height_m = item.optionalNonNegative("z", 0.55);
    c.size_m = item.optionalPositive("size", 0.08);
    // Below a millimetre no camera reads a code, and the micrometre rounding of the writer could
    // turn the size into 0, which this reader refuses (found by fuzzing).
    if (c.size_m < kMinCodeSize_m)
        item.failAt("size",
                    "a code is at least 0.001 m wide, got " + item.child("size").value().dump());
    c.corner_sd_px = item.optionalNonNegative("corner_sd_px", 0.0);
    // An int field: a value beyond it was once stored wrapped (found by fuzzing).
    c.samples = item.optionalIntegerIn("samples", 0, 0, std::numeric_limits<int>::max());
    return c;
}

// Parses a "codes" array; labels must be unique within it.
std::vector<MappedCode> parseCodes(const JsonCursor& array) {
    std::vector<MappedCode> out;
    std::set<std::string> labels;
    for (const auto& item : array.items()) {
        MappedCode c = parseCode(item);
        if (!labels.insert(c.label).second)
            item.failAt("label", "duplicate code label \"" + c.label + "\"");
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<Annotation> parseAnnotations(const std::optional<JsonCursor>& array) {
    std::vector<Annotation> out;
    if (!array)
        return out;
    for (const auto& item : array->items()) {
        item.expectObject();
        item.rejectUnknownKeys({"text", "x", "y"});
        out.push_back({item.requireString("text"),
                       Eigen::Vector2d(item.requireNumber("x"), item.requireNumber("y"))});
    }
    return out;
}

// A name member that must be one of the local maps' observation points.
std::string knownPoint(const JsonCursor& c, const std::set<std::string>& points) {
    const std::string name = c.string();
    if (!points.count(name))
        c.fail("unknown observation point \"" + name + "\" (no local map has it)");
    return name;
}

// Optional `[point, point]` pairs of a global map's own points (links, passages).
std::vector<std::pair<std::string, std::string>>
parsePointPairs(const std::optional<JsonCursor>& array, const std::set<std::string>& own) {
    std::vector<std::pair<std::string, std::string>> out;
    if (!array)
        return out;
    for (const auto& l : array->items()) {
        l.expectArray();
        if (l.size() != 2)
            l.fail("expected [point, point], got " + std::to_string(l.size()) + " values");
        out.emplace_back(knownPoint(l.at(0), own), knownPoint(l.at(1), own));
    }
    return out;
}

GlobalMap parseGlobalMap(const JsonCursor& item, const std::set<std::string>& points,
                         std::set<std::string>& used_points) {
    item.expectObject();
    item.rejectUnknownKeys(
        {"id", "observation_points", "codes", "annotations", "links", "passages", "joins"});
    GlobalMap g;
    g.id = item.requireIntegerIn("id", std::numeric_limits<int>::min(),
                                 std::numeric_limits<int>::max());
    for (const auto& p : item.requireArray("observation_points").items()) {
        p.expectObject();
        p.rejectUnknownKeys({"name", "x", "y", "theta"});
        const std::string name = knownPoint(p.child("name"), points);
        if (!used_points.insert(name).second)
            p.failAt("name", "observation point \"" + name + "\" is in two global maps");
        g.observation_points[name] =
            Pose2(p.requireNumber("x"), p.requireNumber("y"), p.requireNumber("theta"));
    }
    for (auto& c : parseCodes(item.requireArray("codes")))
        g.codes[c.label] = c;
    g.annotations = parseAnnotations(item.optionalArray("annotations"));
    std::set<std::string> own;
    for (const auto& [name, pose] : g.observation_points)
        own.insert(name);
    g.links = parsePointPairs(item.optionalArray("links"), own);
    g.passages = parsePointPairs(item.optionalArray("passages"), own);
    if (auto joins = item.optionalArray("joins"))
        for (const auto& jn : joins->items()) {
            jn.expectObject();
            jn.rejectUnknownKeys({"from", "to", "code", "walked"});
            MapJoin join{knownPoint(jn.child("from"), own), knownPoint(jn.child("to"), own), "",
                         jn.has("walked") && jn.requireBool("walked")};
            if (!join.walked)
                join.code = jn.requireNonEmptyString("code");
            g.joins.push_back(std::move(join));
        }
    return g;
}

} // namespace

nlohmann::ordered_json markerMapToJson(const MarkerMap& map) {
    nlohmann::ordered_json j;
    j["format"] = kFormat;
    j["version"] = 1;
    auto& locals = j["local_maps"] = nlohmann::ordered_json::array();
    for (const auto& m : map.local_maps) {
        nlohmann::ordered_json o;
        o["observation_point"] = m.observation_point;
        if (!m.walked_from.empty())
            o["walked_from"] = m.walked_from;
        if (m.walked_pose)
            o["walked_pose"] = {{"x", q(m.walked_pose->x())},
                                {"y", q(m.walked_pose->y())},
                                {"theta", q(m.walked_pose->theta)}};
        auto& codes = o["codes"] = nlohmann::ordered_json::array();
        for (const auto& c : m.codes)
            codes.push_back(codeJson(c));
        o["annotations"] = annotationsJson(m.annotations);
        locals.push_back(std::move(o));
    }
    auto& globals = j["global_maps"] = nlohmann::ordered_json::array();
    for (const auto& g : map.global_maps) {
        nlohmann::ordered_json o;
        o["id"] = g.id;
        auto& points = o["observation_points"] = nlohmann::ordered_json::array();
        for (const auto& [name, pose] : g.observation_points)
            points.push_back(
                {{"name", name}, {"x", q(pose.x())}, {"y", q(pose.y())}, {"theta", q(pose.theta)}});
        auto& codes = o["codes"] = nlohmann::ordered_json::array();
        for (const auto& [label, c] : g.codes)
            codes.push_back(codeJson(c));
        o["annotations"] = annotationsJson(g.annotations);
        auto& links = o["links"] = nlohmann::ordered_json::array();
        for (const auto& [a, b] : g.links)
            links.push_back({a, b});
        if (!g.passages.empty()) {
            auto& passages = o["passages"] = nlohmann::ordered_json::array();
            for (const auto& [a, b] : g.passages)
                passages.push_back({a, b});
        }
        auto& joins = o["joins"] = nlohmann::ordered_json::array();
        for (const auto& jn : g.joins)
            joins.push_back(
                jn.walked
                    ? nlohmann::ordered_json{{"from", jn.from}, {"to", jn.to}, {"walked", true}}
                    : nlohmann::ordered_json{{"from", jn.from}, {"to", jn.to}, {"code", jn.code}});
        globals.push_back(std::move(o));
    }
    return j;
}

MarkerMap parseMarkerMap(const nlohmann::ordered_json& j, const std::string& source) {
    checkFormat(j, source, kFormat, 1);
    const JsonCursor root(j, source);
    root.rejectUnknownKeys({"format", "version", "local_maps", "global_maps"});
    MarkerMap map;
    std::set<std::string> points;
    for (const auto& item : root.requireArray("local_maps").items()) {
        item.expectObject();
        item.rejectUnknownKeys(
            {"observation_point", "walked_from", "walked_pose", "codes", "annotations"});
        LocalMap m;
        m.observation_point = item.requireNonEmptyString("observation_point");
        if (!points.insert(m.observation_point).second)
            item.failAt("observation_point",
                        "duplicate observation point \"" + m.observation_point + "\"");
        if (item.has("walked_from"))
            m.walked_from = item.requireNonEmptyString("walked_from");
        if (item.has("walked_pose")) {
            if (m.walked_from.empty())
                item.failAt("walked_pose", "a walked pose needs walked_from (the point it is "
                                           "relative to)");
            const JsonCursor w = item.child("walked_pose");
            w.expectObject();
            w.rejectUnknownKeys({"x", "y", "theta"});
            m.walked_pose =
                Pose2(w.requireNumber("x"), w.requireNumber("y"), w.requireNumber("theta"));
        }
        m.codes = parseCodes(item.requireArray("codes"));
        m.annotations = parseAnnotations(item.optionalArray("annotations"));
        map.local_maps.push_back(std::move(m));
    }
    for (size_t i = 0; i < map.local_maps.size(); ++i)
        if (const auto& from = map.local_maps[i].walked_from; !from.empty() && !points.count(from))
            root.child("local_maps")
                .at(i)
                .failAt("walked_from",
                        "unknown observation point \"" + from + "\" (no local map has it)");
    if (auto globals = root.optionalArray("global_maps")) {
        std::set<int> ids;
        std::set<std::string> used_points;
        for (const auto& item : globals->items()) {
            GlobalMap g = parseGlobalMap(item, points, used_points);
            if (!ids.insert(g.id).second)
                item.failAt("id", "duplicate global map id " + std::to_string(g.id));
            map.global_maps.push_back(std::move(g));
        }
    } else {
        map.global_maps = assembleGlobalMaps(map.local_maps);
    }
    return map;
}

MarkerMap loadMarkerMap(const std::string& path) {
    return parseMarkerMap(readOrderedJsonFile(path), path);
}

void saveMarkerMap(const MarkerMap& map, const std::string& path) {
    writeJsonFileAtomic(path, markerMapToJson(map));
}

} // namespace waymark
