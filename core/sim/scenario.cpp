#include "sim/scenario.hpp"

#include "base/input_error.hpp"
#include "base/json_fields.hpp"
#include "base/json_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <climits>
#include <deque>
#include <filesystem>
#include <map>
#include <sstream>

namespace waymark {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kScenarioFormat = "waymark-scenario";
constexpr int kScenarioVersion = 1;

std::string formatNumber(double v) {
    std::ostringstream out;
    out.precision(10);
    out << v;
    return out.str();
}

// Connected components of the corridor graph: two nodes are reachable from each other exactly
// when they share a component, which is all the autopilot's shortest-path routing needs.
std::map<std::string, int> components(const World& w) {
    std::map<std::string, int> comp;
    int next = 0;
    for (const std::string& start : w.node_order) {
        if (comp.count(start))
            continue;
        std::deque<std::string> queue{start};
        comp[start] = next;
        while (!queue.empty()) {
            const std::string n = queue.front();
            queue.pop_front();
            for (const std::string& m : w.neighbours(n))
                if (comp.emplace(m, next).second)
                    queue.push_back(m);
        }
        ++next;
    }
    return comp;
}

class ScenarioParser {
  public:
    ScenarioParser(const Json& j, const std::string& source, const std::string& baseDir)
        : root_(j, source), baseDir_(baseDir) {
        scenario_.source = source;
    }

    Scenario parse() {
        checkFormat(root_.value(), root_.source(), kScenarioFormat, kScenarioVersion);
        parseModality();
        // Only the lights modality is implemented; the others keep their fields open while
        // their designs settle, so that their scenario files are not rejected prematurely.
        strict_ = scenario_.modality == "lights";
        if (strict_)
            root_.rejectUnknownKeys({"format", "version", "name", "world", "modality", "seed",
                                     "robot", "learn", "routes", "faults"});
        if (scenario_.modality == "markers") {
            root_.rejectUnknownKeys({"format", "version", "name", "world", "modality", "seed",
                                     "robot", "learn", "tasks"});
            scenario_.name = root_.requireNonEmptyString("name");
            parseWorldField();
            parseSeed();
            scenario_.markers = parseMarkersSpec(root_, scenario_.world);
            return std::move(scenario_);
        }
        if (scenario_.modality == "topo") {
            root_.rejectUnknownKeys({"format", "version", "name", "world", "modality", "seed",
                                     "robot", "explore", "localize", "tasks"});
            scenario_.name = root_.requireNonEmptyString("name");
            parseWorldField();
            parseSeed();
            parseRobot();
            scenario_.topo = parseTopoSpec(root_, scenario_.world);
            return std::move(scenario_);
        }
        scenario_.name = root_.requireNonEmptyString("name");
        parseWorldField();
        components_ = components(scenario_.world);
        parseSeed();
        parseRobot();
        parseLearn();
        parseRoutes();
        parseFaults();
        return std::move(scenario_);
    }

  private:
    void parseModality() {
        const auto m = root_.optionalChild("modality");
        if (!m)
            return;
        const std::string value = m->string();
        if (value != "lights" && value != "markers" && value != "topo")
            m->fail("unknown modality \"" + value + "\" (expected one of: lights, markers, topo)");
        scenario_.modality = value;
    }

    void parseWorldField() {
        const JsonCursor w = root_.child("world");
        if (w.value().is_string()) {
            scenario_.world_path = w.string();
            if (scenario_.world_path.empty())
                w.fail("must not be empty");
            // Errors inside the world file name the world file itself (loadWorld's source).
            const std::filesystem::path resolved =
                std::filesystem::path(baseDir_) / scenario_.world_path;
            scenario_.world = loadWorld(resolved.string());
        } else if (w.value().is_object()) {
            scenario_.world = parseWorld(w.value(), root_.source(), w.pointer());
        } else {
            w.fail("expected a world file name (string) or a world object, got " +
                   describeJsonValue(w.value()));
        }
    }

    void parseSeed() {
        const auto s = root_.optionalChild("seed");
        if (!s)
            return;
        const std::int64_t seed = s->integer();
        if (seed < 0)
            s->fail("must be >= 0, got " + s->value().dump());
        if (seed > static_cast<std::int64_t>(UINT_MAX))
            s->fail("must be <= " + std::to_string(UINT_MAX) + ", got " + s->value().dump());
        scenario_.seed = static_cast<unsigned>(seed);
    }

    void parseRobot() {
        const auto r = root_.optionalObject("robot");
        if (!r)
            return;
        if (strict_)
            r->rejectUnknownKeys({"wheel_base", "speed", "odometry"});
        if (scenario_.modality == "topo")
            r->rejectUnknownKeys({"wheel_base", "speed", "odometry", "depth"});
        RobotSpec& spec = scenario_.robot;
        spec.wheel_base = r->optionalPositive("wheel_base", spec.wheel_base);
        spec.speed = r->optionalPositive("speed", spec.speed);
        const auto o = r->optionalObject("odometry");
        if (!o)
            return;
        if (strict_)
            o->rejectUnknownKeys({"left_scale", "right_scale", "noise"});
        spec.odometry.left_scale = o->optionalPositive("left_scale", spec.odometry.left_scale);
        spec.odometry.right_scale = o->optionalPositive("right_scale", spec.odometry.right_scale);
        spec.odometry.noise = o->optionalNonNegative("noise", spec.odometry.noise);
    }

    // Returns the node named by string `c`, which must exist in the world.
    std::string nodeName(const JsonCursor& c) const {
        std::string name = c.string();
        if (scenario_.world.nodes.count(name) == 0)
            c.fail("unknown node \"" + name + "\"");
        return name;
    }

    // Throws at `c` unless `node` can be reached from `previous` through corridors.
    void requireReachable(const JsonCursor& c, const std::string& previous,
                          const std::string& node) const {
        if (components_.at(previous) != components_.at(node))
            c.fail("node \"" + node + "\" is not reachable from \"" + previous +
                   "\" through corridors");
    }

    void parseLearn() {
        const JsonCursor learn = root_.requireObject("learn");
        if (strict_)
            learn.rejectUnknownKeys({"tour", "mark_crossings"});
        const JsonCursor tour = learn.requireArray("tour");
        if (tour.size() < 2)
            tour.fail("needs at least 2 nodes, got " + std::to_string(tour.size()));
        for (const JsonCursor& item : tour.items()) {
            std::string node = nodeName(item);
            if (!scenario_.learn.tour.empty()) {
                const std::string& previous = scenario_.learn.tour.back();
                if (node == previous)
                    item.fail("same node as the previous item (\"" + node + "\")");
                requireReachable(item, previous, node);
            }
            scenario_.learn.tour.push_back(std::move(node));
        }
        scenario_.learn.mark_crossings = learn.optionalBool("mark_crossings", true);
    }

    ViaItem parseViaItem(const JsonCursor& c) const {
        ViaItem item;
        if (c.value().is_string()) {
            item.node = nodeName(c);
            return item;
        }
        if (!c.value().is_object())
            c.fail("expected a node name or an object {node, toward, distance}, got " +
                   describeJsonValue(c.value()));
        if (strict_)
            c.rejectUnknownKeys({"node", "toward", "distance"});
        item.node = nodeName(c.child("node"));
        const JsonCursor toward = c.child("toward");
        item.toward = nodeName(toward);
        const World& w = scenario_.world;
        const auto near = w.neighbours(item.node);
        if (std::find(near.begin(), near.end(), *item.toward) == near.end())
            toward.fail("\"" + *item.toward + "\" is not joined to \"" + item.node +
                        "\" by an edge");
        const JsonCursor distance = c.child("distance");
        item.distance = distance.nonNegative();
        const double length = (w.nodes.at(*item.toward) - w.nodes.at(item.node)).norm();
        if (item.distance > length)
            distance.fail("must be <= " + formatNumber(length) + " (the length of corridor " +
                          item.node + "-" + *item.toward + "), got " + distance.value().dump());
        return item;
    }

    void parseRoutes() {
        const auto routes = root_.optionalArray("routes");
        if (!routes)
            return;
        std::map<std::string, std::string> seen; // name -> pointer of its first use
        for (const JsonCursor& r : routes->items()) {
            r.expectObject();
            if (strict_)
                r.rejectUnknownKeys({"name", "via"});
            ScenarioRoute route;
            route.name = r.requireNonEmptyString("name");
            const auto [it, inserted] = seen.emplace(route.name, r.pointerTo("name"));
            if (!inserted)
                r.failAt("name", "duplicate route name \"" + route.name + "\" (first used at " +
                                     it->second + ")");
            const JsonCursor via = r.requireArray("via");
            if (via.size() < 2)
                via.fail("needs at least 2 items, got " + std::to_string(via.size()));
            for (const JsonCursor& c : via.items()) {
                ViaItem item = parseViaItem(c);
                if (!route.via.empty()) {
                    const ViaItem& prev = route.via.back();
                    if (!item.isPoint() && !prev.isPoint() && item.node == prev.node)
                        c.fail("same node as the previous item (\"" + item.node + "\")");
                    if (item.isPoint() && prev.isPoint() && item.node == prev.node &&
                        item.toward == prev.toward && item.distance == prev.distance)
                        c.fail("same point as the previous item");
                    requireReachable(c, prev.node, item.node);
                }
                route.via.push_back(std::move(item));
            }
            scenario_.routes.push_back(std::move(route));
        }
    }

    void parseFaults() {
        const auto f = root_.optionalObject("faults");
        if (!f)
            return;
        f->rejectUnknownKeys({"lights_off", "lights_off_fraction"});
        FaultSpec& faults = scenario_.faults;
        if (const auto off = f->optionalArray("lights_off"))
            for (const JsonCursor& item : off->items()) {
                std::string id = item.string();
                if (!scenario_.world.findLight(id))
                    item.fail("unknown world light \"" + id + "\"");
                if (std::find(faults.lights_off.begin(), faults.lights_off.end(), id) !=
                    faults.lights_off.end())
                    item.fail("light \"" + id + "\" is listed twice");
                faults.lights_off.push_back(std::move(id));
            }
        faults.lights_off_fraction = f->optionalNonNegative("lights_off_fraction", 0.0);
        if (faults.lights_off_fraction > 1.0)
            f->failAt("lights_off_fraction",
                      "must be <= 1, got " + formatNumber(faults.lights_off_fraction));
    }

    JsonCursor root_;
    std::string baseDir_;
    Scenario scenario_;
    bool strict_ = true;
    std::map<std::string, int> components_;
};

} // namespace

Scenario parseScenario(const nlohmann::ordered_json& j, const std::string& source,
                       const std::string& baseDir) {
    return ScenarioParser(j, source, baseDir).parse();
}

Scenario parseScenario(const nlohmann::json& j, const std::string& source,
                       const std::string& baseDir) {
    const nlohmann::ordered_json ordered(j);
    return ScenarioParser(ordered, source, baseDir).parse();
}

Scenario loadScenario(const std::string& path) {
    const nlohmann::ordered_json j = readOrderedJsonFile(path);
    return parseScenario(j, path, std::filesystem::path(path).parent_path().string());
}

} // namespace waymark
