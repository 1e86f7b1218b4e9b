#include "sim/world.hpp"

#include "base/input_error.hpp"
#include "base/json_fields.hpp"
#include "base/json_file.hpp"
#include "geometry/angles.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace waymark {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kWorldFormat = "waymark-world";
constexpr int kWorldVersion = 1;

std::string items(std::size_t n) {
    return std::to_string(n) + (n == 1 ? " item" : " items");
}

// Reads a point written as [x, y].
Eigen::Vector2d readPoint(const JsonCursor& c) {
    if (!c.value().is_array())
        c.fail("expected an array [x, y], got " + describeJsonValue(c.value()));
    if (c.size() != 2)
        c.fail("expected 2 numbers [x, y], got " + items(c.size()));
    return {c.at(0).number(), c.at(1).number()};
}

void parseCorridors(const JsonCursor& corridors, World& w) {
    corridors.rejectUnknownKeys({"width", "nodes", "edges"});
    w.corridor_width = corridors.requirePositive("width");

    const JsonCursor nodes = corridors.requireObject("nodes");
    if (nodes.size() == 0)
        nodes.fail("must contain at least one node");
    for (const auto& [name, value] : nodes.members()) {
        if (name.empty())
            value.fail("node name must not be empty");
        w.nodes[name] = readPoint(value);
        w.node_order.push_back(name);
    }

    const JsonCursor edges = corridors.requireArray("edges");
    std::map<std::pair<std::string, std::string>, std::string> seen; // unordered pair -> pointer
    for (const JsonCursor& e : edges.items()) {
        if (!e.value().is_array())
            e.fail("expected an array [from, to], got " + describeJsonValue(e.value()));
        if (e.size() != 2)
            e.fail("expected 2 node names [from, to], got " + items(e.size()));
        CorridorEdge edge;
        for (std::size_t k = 0; k < 2; ++k) {
            const JsonCursor end = e.at(k);
            std::string name = end.string();
            if (w.nodes.count(name) == 0)
                end.fail("unknown node \"" + name + "\"");
            (k == 0 ? edge.from : edge.to) = std::move(name);
        }
        if (edge.from == edge.to)
            e.fail("edge joins node \"" + edge.from + "\" to itself");
        const auto key = std::minmax(edge.from, edge.to);
        const auto [it, inserted] = seen.emplace(std::pair(key.first, key.second), e.pointer());
        if (!inserted)
            e.fail("duplicate edge " + edge.from + "-" + edge.to + " (same as " + it->second + ")");
        // A zero-length corridor has no direction to orient its lights along.
        if ((w.nodes[edge.from] - w.nodes[edge.to]).norm() == 0.0)
            e.fail("edge " + edge.from + "-" + edge.to +
                   " has zero length (both nodes are at the same position)");
        w.edges.push_back(std::move(edge));
    }
}

void parseCeiling(const JsonCursor& root, World& w) {
    const auto c = root.optionalObject("ceiling");
    if (!c)
        return;
    c->rejectUnknownKeys({"height", "spacing", "light_length", "light_width"});
    const Ceiling d;
    w.ceiling.height = c->optionalPositive("height", d.height);
    w.ceiling.spacing = c->optionalPositive("spacing", d.spacing);
    w.ceiling.light_length = c->optionalPositive("light_length", d.light_length);
    w.ceiling.light_width = c->optionalPositive("light_width", d.light_width);
}

void parseLights(const JsonCursor& root, World& w) {
    const auto lights = root.optionalArray("lights");
    if (!lights) {
        w.lights = placeAutomaticLights(w);
        w.lights_automatic = true;
        return;
    }
    std::map<std::string, std::string> seen; // id -> pointer of its first use
    for (const JsonCursor& l : lights->items()) {
        l.expectObject();
        l.rejectUnknownKeys({"id", "x", "y", "theta", "length", "width"});
        WorldLight light;
        light.id = l.requireNonEmptyString("id");
        const auto [it, inserted] = seen.emplace(light.id, l.pointerTo("id"));
        if (!inserted)
            l.failAt("id",
                     "duplicate light id \"" + light.id + "\" (first used at " + it->second + ")");
        light.x = l.requireNumber("x");
        light.y = l.requireNumber("y");
        light.theta = wrapAngle(l.requireNumber("theta"));
        light.length = l.optionalPositive("length", w.ceiling.light_length);
        light.width = l.optionalPositive("width", w.ceiling.light_width);
        w.lights.push_back(std::move(light));
    }
}

void parseCodes(const JsonCursor& root, World& w) {
    const auto codes = root.optionalArray("codes");
    if (!codes)
        return;
    std::map<std::string, std::string> seen;
    for (const JsonCursor& c : codes->items()) {
        c.expectObject();
        c.rejectUnknownKeys({"label", "x", "y", "z", "yaw", "size"});
        WorldCode code;
        code.label = c.requireNonEmptyString("label");
        const auto [it, inserted] = seen.emplace(code.label, c.pointerTo("label"));
        if (!inserted)
            c.failAt("label", "duplicate code label \"" + code.label + "\" (first used at " +
                                  it->second + ")");
        code.x = c.requireNumber("x");
        code.y = c.requireNumber("y");
        code.z = c.optionalNumber("z", code.z);
        code.yaw = wrapAngle(c.requireNumber("yaw"));
        code.size = c.optionalPositive("size", code.size);
        w.codes.push_back(std::move(code));
    }
}

void parseWalls(const JsonCursor& root, World& w) {
    const auto walls = root.optionalArray("walls");
    if (!walls)
        return;
    for (const JsonCursor& poly : walls->items()) {
        if (!poly.value().is_array())
            poly.fail("expected an array of points [[x, y], ...], got " +
                      describeJsonValue(poly.value()));
        if (poly.size() < 2)
            poly.fail("a wall needs at least 2 points, got " + std::to_string(poly.size()));
        std::vector<Eigen::Vector2d> points;
        for (const JsonCursor& p : poly.items())
            points.push_back(readPoint(p));
        w.walls.push_back(std::move(points));
    }
}

void parseWindows(const JsonCursor& root, World& w) {
    const auto windows = root.optionalArray("windows");
    if (!windows)
        return;
    for (const JsonCursor& c : windows->items()) {
        c.expectObject();
        c.rejectUnknownKeys({"x", "y", "radius", "intensity"});
        WorldWindow win;
        win.x = c.requireNumber("x");
        win.y = c.requireNumber("y");
        win.radius = c.requirePositive("radius");
        win.intensity = c.optionalNonNegative("intensity", 1.0);
        w.windows.push_back(win);
    }
}

void parseDoors(const JsonCursor& root, World& w) {
    const auto doors = root.optionalArray("doors");
    if (!doors)
        return;
    for (const JsonCursor& c : doors->items()) {
        c.expectObject();
        c.rejectUnknownKeys({"edge", "at", "side", "width", "depth"});
        WorldDoor door;
        const JsonCursor edge = c.requireArray("edge");
        if (edge.size() != 2)
            edge.fail("expected 2 node names [from, to], got " + items(edge.size()));
        door.from = edge.at(0).string();
        door.to = edge.at(1).string();
        const bool joined = std::any_of(w.edges.begin(), w.edges.end(), [&](const CorridorEdge& e) {
            return (e.from == door.from && e.to == door.to) ||
                   (e.from == door.to && e.to == door.from);
        });
        if (!joined)
            edge.fail("no corridor joins \"" + door.from + "\" and \"" + door.to + "\"");
        door.width = c.optionalPositive("width", door.width);
        door.depth = c.optionalPositive("depth", door.depth);
        door.at = c.requireNumber("at");
        const double length = (w.nodes.at(door.to) - w.nodes.at(door.from)).norm();
        // The recess must open onto the corridor's own wall, clear of the junctions' corners.
        const double margin = 0.5 * (w.corridor_width + door.width);
        if (door.at < margin || door.at > length - margin)
            c.failAt("at", "a door " + std::to_string(door.width) + " m wide must be between " +
                               std::to_string(margin) + " and " + std::to_string(length - margin) +
                               " m along the " + std::to_string(length) + " m corridor");
        const std::string side = c.requireNonEmptyString("side");
        if (side != "left" && side != "right")
            c.failAt("side", "expected \"left\" or \"right\", got \"" + side + "\"");
        door.left = side == "left";
        w.doors.push_back(std::move(door));
    }
}

void parseObstacles(const JsonCursor& root, World& w) {
    const auto obstacles = root.optionalArray("obstacles");
    if (!obstacles)
        return;
    for (const JsonCursor& c : obstacles->items()) {
        c.expectObject();
        c.rejectUnknownKeys({"x", "y", "size"});
        WorldObstacle o;
        o.x = c.requireNumber("x");
        o.y = c.requireNumber("y");
        const JsonCursor size = c.requireArray("size");
        if (size.size() != 2)
            size.fail("expected 2 numbers [width, depth], got " + items(size.size()));
        o.width = size.at(0).number();
        o.depth = size.at(1).number();
        if (o.width <= 0 || o.depth <= 0)
            size.fail("width and depth must be positive");
        w.obstacles.push_back(o);
    }
}

Json pointJson(const Eigen::Vector2d& p) {
    return Json::array({p.x(), p.y()});
}

} // namespace

const WorldLight* World::findLight(const std::string& id) const {
    for (const WorldLight& l : lights)
        if (l.id == id)
            return &l;
    return nullptr;
}

std::vector<std::string> World::neighbours(const std::string& node) const {
    std::vector<std::string> out;
    for (const CorridorEdge& e : edges) {
        if (e.from == node)
            out.push_back(e.to);
        if (e.to == node)
            out.push_back(e.from);
    }
    return out;
}

std::vector<WorldLight> placeAutomaticLights(const World& world) {
    std::vector<WorldLight> out;
    const Ceiling& c = world.ceiling;
    const auto make = [&c](std::string id, const Eigen::Vector2d& p, double theta) {
        WorldLight l;
        l.id = std::move(id);
        l.x = p.x();
        l.y = p.y();
        l.theta = wrapAngle(theta);
        l.length = c.light_length;
        l.width = c.light_width;
        return l;
    };

    // Node lights point from the node toward the other end of its first listed edge; a light
    // is symmetric, so only the orientation modulo pi is meaningful.
    for (const std::string& name : world.node_order) {
        const Eigen::Vector2d p = world.nodes.at(name);
        double theta = 0.0;
        for (const CorridorEdge& e : world.edges) {
            if (e.from != name && e.to != name)
                continue;
            const Eigen::Vector2d d = world.nodes.at(e.from == name ? e.to : e.from) - p;
            theta = std::atan2(d.y(), d.x());
            break;
        }
        out.push_back(make("N:" + name, p, theta));
    }

    for (const CorridorEdge& e : world.edges) {
        const Eigen::Vector2d a = world.nodes.at(e.from);
        const Eigen::Vector2d d = world.nodes.at(e.to) - a;
        const double length = d.norm();
        // A far node or a tiny spacing would overflow lround and ask for billions of lights
        // (found by tests/fuzz/world).
        const double count = length / c.spacing;
        if (!(count < 1e6))
            throw InputError("world", "/edges",
                             "edge " + e.from + "-" + e.to + " would hold " +
                                 std::to_string(count) + " automatic lights (at most 1000000)");
        const long m = std::max(0L, std::lround(count) - 1);
        const double theta = std::atan2(d.y(), d.x());
        for (long k = 1; k <= m; ++k) {
            const double f = static_cast<double>(k) / static_cast<double>(m + 1);
            out.push_back(
                make("E:" + e.from + "-" + e.to + ":" + std::to_string(k), a + f * d, theta));
        }
    }
    return out;
}

World parseWorld(const nlohmann::ordered_json& j, const std::string& source,
                 const std::string& pointerPrefix) {
    checkFormat(j, source, kWorldFormat, kWorldVersion, pointerPrefix);
    const JsonCursor root(j, source, pointerPrefix);
    root.rejectUnknownKeys({"format", "version", "name", "corridors", "ceiling", "lights", "codes",
                            "walls", "windows", "doors", "obstacles"});
    World w;
    w.name = root.requireNonEmptyString("name");
    parseCorridors(root.requireObject("corridors"), w);
    parseCeiling(root, w); // before the lights: their default size comes from the ceiling
    parseLights(root, w);
    parseCodes(root, w);
    parseWalls(root, w);
    parseWindows(root, w);
    parseDoors(root, w);
    parseObstacles(root, w);
    return w;
}

World parseWorld(const nlohmann::json& j, const std::string& source,
                 const std::string& pointerPrefix) {
    return parseWorld(nlohmann::ordered_json(j), source, pointerPrefix);
}

World loadWorld(const std::string& path) {
    return parseWorld(readOrderedJsonFile(path), path);
}

nlohmann::ordered_json worldToOrderedJson(const World& world) {
    Json j;
    j["format"] = kWorldFormat;
    j["version"] = kWorldVersion;
    j["name"] = world.name;

    Json nodes = Json::object();
    for (const std::string& name : world.node_order)
        nodes[name] = pointJson(world.nodes.at(name));
    Json edges = Json::array();
    for (const CorridorEdge& e : world.edges)
        edges.push_back(Json::array({e.from, e.to}));
    j["corridors"] = {{"width", world.corridor_width}, {"nodes", nodes}, {"edges", edges}};

    const Ceiling& c = world.ceiling;
    j["ceiling"] = {{"height", c.height},
                    {"spacing", c.spacing},
                    {"light_length", c.light_length},
                    {"light_width", c.light_width}};

    if (!world.lights_automatic) {
        Json lights = Json::array();
        for (const WorldLight& l : world.lights)
            lights.push_back({{"id", l.id},
                              {"x", l.x},
                              {"y", l.y},
                              {"theta", l.theta},
                              {"length", l.length},
                              {"width", l.width}});
        j["lights"] = lights;
    }
    if (!world.codes.empty()) {
        Json codes = Json::array();
        for (const WorldCode& k : world.codes)
            codes.push_back({{"label", k.label},
                             {"x", k.x},
                             {"y", k.y},
                             {"z", k.z},
                             {"yaw", k.yaw},
                             {"size", k.size}});
        j["codes"] = codes;
    }
    if (!world.walls.empty()) {
        Json walls = Json::array();
        for (const auto& poly : world.walls) {
            Json points = Json::array();
            for (const Eigen::Vector2d& p : poly)
                points.push_back(pointJson(p));
            walls.push_back(points);
        }
        j["walls"] = walls;
    }
    if (!world.windows.empty()) {
        Json windows = Json::array();
        for (const WorldWindow& win : world.windows)
            windows.push_back(
                {{"x", win.x}, {"y", win.y}, {"radius", win.radius}, {"intensity", win.intensity}});
        j["windows"] = windows;
    }
    if (!world.doors.empty()) {
        Json doors = Json::array();
        for (const WorldDoor& d : world.doors)
            doors.push_back({{"edge", Json::array({d.from, d.to})},
                             {"at", d.at},
                             {"side", d.left ? "left" : "right"},
                             {"width", d.width},
                             {"depth", d.depth}});
        j["doors"] = doors;
    }
    if (!world.obstacles.empty()) {
        Json obstacles = Json::array();
        for (const WorldObstacle& o : world.obstacles)
            obstacles.push_back(
                {{"x", o.x}, {"y", o.y}, {"size", Json::array({o.width, o.depth})}});
        j["obstacles"] = obstacles;
    }
    return j;
}

nlohmann::json worldToJson(const World& world) {
    return nlohmann::json(worldToOrderedJson(world));
}

} // namespace waymark
