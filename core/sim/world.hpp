#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace waymark {

// One ceiling light of the world (ground truth; only the simulator and evaluation read it).
struct WorldLight {
    std::string id;
    double x = 0, y = 0, theta = 0;
    double length = 1.2, width = 0.15;
};

// One DataMatrix code on a wall (markers modality).
struct WorldCode {
    std::string label;
    double x = 0, y = 0, z = 0.55, yaw = 0, size = 0.08;
};

// A sunlit window: ceiling brightness added around (x, y) with the given radius (metres).
struct WorldWindow {
    double x = 0, y = 0, radius = 2.0, intensity = 1.0;
};

struct CorridorEdge {
    std::string from, to;
};

// An open door on a corridor wall: a recess `width` wide and `depth` deep whose middle is `at`
// metres from `from` toward `to`, on the left or right of that direction. Depth sensors see it
// as a narrow outlet (the topological modality must not take it for a corridor).
struct WorldDoor {
    std::string from, to;
    double at = 0.0;
    bool left = true;
    double width = 0.9, depth = 0.6;
};

// A box standing in a corridor (axis-aligned, centred on x, y; metres).
struct WorldObstacle {
    double x = 0, y = 0, width = 0.5, depth = 0.5;
};

struct Ceiling {
    double height = 2.6, spacing = 5.0, light_length = 1.2, light_width = 0.15;
};

// The simulated building: corridor graph, ceiling, lights, codes and walls (DESIGN.md §3).
struct World {
    std::string name;
    double corridor_width = 2.4;
    std::map<std::string, Eigen::Vector2d> nodes;
    std::vector<std::string> node_order; // nodes in file order
    std::vector<CorridorEdge> edges;
    Ceiling ceiling;
    std::vector<WorldLight> lights; // explicit, or placed automatically when absent in the file
    bool lights_automatic = false;
    std::vector<WorldCode> codes;
    std::vector<std::vector<Eigen::Vector2d>> walls;
    std::vector<WorldWindow> windows;
    std::vector<WorldDoor> doors;
    std::vector<WorldObstacle> obstacles;

    // Returns the light with this id, or nullptr.
    const WorldLight* findLight(const std::string& id) const;
    // Returns the names of the nodes joined to `node` by an edge, in edge order.
    std::vector<std::string> neighbours(const std::string& node) const;
};

// Returns the automatic lights of DESIGN.md §3: one at every node (along its first listed edge)
// and round(L / spacing) - 1 evenly spaced on every edge, with ids "N:<node>" and
// "E:<from>-<to>:<k>".
std::vector<WorldLight> placeAutomaticLights(const World& world);

// Parses a world object; `source` names the file in error messages and `pointerPrefix` is
// put before every field pointer (e.g. "/world" for a world inline in a scenario). Throws
// InputError. Node order (which orders the automatic lights) is the order of the keys in `j`.
World parseWorld(const nlohmann::ordered_json& j, const std::string& source,
                 const std::string& pointerPrefix = "");

// Same as above for an nlohmann::json, whose object keys are sorted: node_order becomes
// alphabetical. Prefer the ordered_json overload (loadWorld uses it).
World parseWorld(const nlohmann::json& j, const std::string& source,
                 const std::string& pointerPrefix = "");

// Reads and parses a world file. Throws InputError.
World loadWorld(const std::string& path);

// Returns the world as a JSON object of format waymark-world version 1. Automatic lights are
// left out (the reader places them again); explicit lights are written.
nlohmann::json worldToJson(const World& world);

// Same as worldToJson, keeping nodes in node_order so that parsing it back gives the same world.
nlohmann::ordered_json worldToOrderedJson(const World& world);

} // namespace waymark
