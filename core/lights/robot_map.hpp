#pragma once

#include "geometry/pose2.hpp"

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// One odometry sample: time (s) and pose in robot-map coordinates.
struct TrajectoryPoint {
    double t = 0.0;
    Pose2 pose;
};

// One light record of the robot map: a physical light passed twice is recorded twice.
struct RobotMapLight {
    std::string id;
    Pose2 pose;                          // theta modulo pi, in [-pi/2, pi/2)
    size_t index = 0;                    // trajectory row the light was recorded at
    std::optional<std::string> crossing; // the operator's label
    std::optional<std::string> truth;    // world light id, simulation only
};

// The map the robot learns: its odometry trajectory and the lights seen along it (paper §3).
struct RobotMap {
    std::string map_id;
    std::vector<TrajectoryPoint> trajectory;
    std::vector<RobotMapLight> lights;
    double metres_per_pixel = 0.0; // camera calibration learned with the map (paper §5)

    // Returns the light record with this id, or nullptr.
    const RobotMapLight* findLight(const std::string& id) const;
};

// Returns the robot map as JSON of format waymark-robot-map version 1, map_id included.
nlohmann::ordered_json robotMapToJson(const RobotMap& map);

// Returns the content hash of a map (sha256 hex of its canonical JSON without map_id).
std::string computeMapId(const RobotMap& map);

// Parses a robot-map object; `source` names the file in messages. Throws InputError.
RobotMap parseRobotMap(const nlohmann::ordered_json& j, const std::string& source);

// Reads a robot-map file. Throws InputError.
RobotMap loadRobotMap(const std::string& path);

// Writes a robot-map file atomically (temporary + rename).
void saveRobotMap(const RobotMap& map, const std::string& path);

} // namespace waymark
