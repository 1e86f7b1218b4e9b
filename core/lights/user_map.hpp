#pragma once

#include "geometry/pose2.hpp"
#include "lights/robot_map.hpp"

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// One physical light of the user map and the robot-map records (instances) it stands for.
struct UserLight {
    std::string id;
    Pose2 pose; // theta modulo pi
    std::vector<std::string> instances;
    std::optional<std::string> truth; // world light id, simulation only
};

enum class CycleKind { Loop, DeadEnd };

// How the user map's geometry was corrected: the paper's eq. 1-2, cycle by cycle, or least
// squares over every loop constraint at once (same lights and cycles either way).
enum class UserMapMethod { Paper, LeastSquares };

// A cycle between two robot-map instances of one light, closed when building the user map.
struct ClosedCycle {
    std::string from, to; // robot-map light ids, `from` driven first
    CycleKind kind = CycleKind::Loop;
    int p = 0;                   // the half-turn count chosen for the heading phase (eq. 1)
    double heading_change = 0.0; // total rotation spread along the cycle, rad
    double offset_m = 0.0;       // offset removed by eq. 2, metres
};

// The topologically corrected map shown to the operator (paper §4.1): the corrected trajectory,
// one light per physical light, the cycles closed to get there.
struct UserMap {
    std::string robot_map_id;
    std::vector<TrajectoryPoint> trajectory; // same rows as the robot map, corrected
    std::vector<UserLight> lights;
    std::vector<ClosedCycle> cycles;
    UserMapMethod method = UserMapMethod::Paper;

    // Returns the user light with this id, or nullptr.
    const UserLight* findLight(const std::string& id) const;
    // Returns the user light that holds robot-map instance `instance`, or nullptr.
    const UserLight* lightOfInstance(const std::string& instance) const;
};

// Returns "loop" or "dead-end".
const char* toString(CycleKind kind);

// Returns "eq1-2" or "least-squares".
const char* toString(UserMapMethod method);

// Returns the method named `name` ("eq1-2" or "least-squares"), or nothing.
std::optional<UserMapMethod> userMapMethodFromString(const std::string& name);

// Returns the user map as JSON of format waymark-user-map version 1.
nlohmann::ordered_json userMapToJson(const UserMap& map);

// Parses a user-map object; `source` names the file in messages. Throws InputError.
UserMap parseUserMap(const nlohmann::ordered_json& j, const std::string& source);

// Reads a user-map file. Throws InputError.
UserMap loadUserMap(const std::string& path);

// Writes a user-map file atomically.
void saveUserMap(const UserMap& map, const std::string& path);

} // namespace waymark
