#pragma once

#include "sim/markers_scenario.hpp"
#include "sim/topo_scenario.hpp"
#include "sim/world.hpp"

#include <optional>
#include <string>
#include <vector>

namespace waymark {

struct OdometryError {
    double left_scale = 1.0, right_scale = 1.0;
    double noise = 0.0; // standard deviation of the distance error per metre driven, metres
};

struct RobotSpec {
    double wheel_base = 0.40;
    double speed = 0.4; // m/s
    OdometryError odometry;
};

struct LearnSpec {
    std::vector<std::string> tour;
    bool mark_crossings = true;
};

// One item of a route's `via`: a corridor node, or a point `distance` metres from `node`
// toward `toward`.
struct ViaItem {
    std::string node;
    std::optional<std::string> toward;
    double distance = 0.0;
    bool isPoint() const { return toward.has_value(); }
};

// Faults applied while the routes are driven (never while learning): lights that are dark.
struct FaultSpec {
    std::vector<std::string> lights_off; // world light ids
    double lights_off_fraction = 0.0;    // a seeded random share of the other lights, 0..1
};

struct ScenarioRoute {
    std::string name;
    std::vector<ViaItem> via;
};

// A simulation scenario (DESIGN.md §3); `world` is already loaded.
struct Scenario {
    std::string name;
    std::string source;     // path of the scenario file, for messages
    std::string world_path; // as written in the file, empty when inline
    World world;
    std::string modality = "lights";
    unsigned seed = 1;
    RobotSpec robot;
    LearnSpec learn;
    std::vector<ScenarioRoute> routes;
    FaultSpec faults;
    std::optional<MarkersSpec> markers; // modality "markers": robot, learn and tasks
    std::optional<TopoSpec> topo;       // modality "topo": depth camera, explore, localize, tasks
};

// Parses a scenario object; relative world paths resolve against `baseDir`. Errors inside a
// world file name that file; errors in an inline world name `source` and "/world/...". Throws
// InputError. Keys keep their order in `j` (the node order of an inline world).
Scenario parseScenario(const nlohmann::ordered_json& j, const std::string& source,
                       const std::string& baseDir);

// Same as above for an nlohmann::json (sorted keys: an inline world's nodes become
// alphabetical). Prefer the ordered_json overload (loadScenario uses it).
Scenario parseScenario(const nlohmann::json& j, const std::string& source,
                       const std::string& baseDir);

// Reads and parses a scenario file and the world it names. Throws InputError.
Scenario loadScenario(const std::string& path);

} // namespace waymark
