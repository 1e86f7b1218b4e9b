#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace waymark {

// A route point anchored on a user-map light (DESIGN.md §3): `instance` is the robot-map record
// the local view showed (or nothing: conversion chooses); `offset` is from that record, in
// robot-map axes, metres.
struct Waypoint {
    std::string light;
    std::optional<std::string> instance;
    Eigen::Vector2d offset = Eigen::Vector2d::Zero();
};

// A route drawn on the user map.
struct Route {
    std::string name;
    std::vector<Waypoint> waypoints;
};

// Drive straight from `from` to `to` (robot-map coordinates).
struct SegmentStep {
    Eigen::Vector2d from, to;
    std::optional<int> waypoint;     // the route waypoint (0-based) this segment ends at, if any
    std::vector<std::string> lights; // map lights the segment passes (its landmarks), in order
};

// Re-attach the pose from record `from_light` to record `to_light` of the same physical light:
// p' = pos(to) + R(rotation) (p - pos(from)), theta' = theta + rotation. `rotation` is the exact
// phase between the two records (their orientations are only known modulo pi).
struct JumpStep {
    std::string from_light, to_light;
    double rotation = 0.0;
};

using MissionStep = std::variant<SegmentStep, JumpStep>;

// The `format` of a mission file (docs/formats.md).
inline constexpr const char* kMissionFormat = "waymark-mission";

// What the robot drives: steps in robot-map coordinates for the map `map_id`.
struct Mission {
    std::string map_id;
    std::string name;
    std::vector<MissionStep> steps;

    // Returns the number of segment steps and of jump steps.
    std::pair<int, int> counts() const;
    // Returns the summed length of the segments, metres.
    double length() const;
};

// Returns the route as JSON of format waymark-route version 1.
nlohmann::ordered_json routeToJson(const Route& route);
// Parses a route object. Throws InputError.
Route parseRoute(const nlohmann::ordered_json& j, const std::string& source);
// Reads a route file. Throws InputError.
Route loadRoute(const std::string& path);

// Returns the mission as JSON of format waymark-mission version 1.
nlohmann::ordered_json missionToJson(const Mission& mission);
// Parses a mission object. Throws InputError.
Mission parseMission(const nlohmann::ordered_json& j, const std::string& source);
// Reads a mission file. Throws InputError.
Mission loadMission(const std::string& path);

} // namespace waymark
