#pragma once

#include "lights/user_map.hpp"
#include "sim/world.hpp"

#include <nlohmann/json.hpp>

namespace waymark {

// The `user_map` section of the scenario report (DESIGN.md §3).
struct UserMapFigures {
    int lights = 0;
    int cycles_closed = 0;
    int dead_ends = 0;
    int duplicate_lights_left = 0; // user lights beyond the first that share one world light
    double rms_error_m = 0.0;      // after the best similarity alignment to the world
    double time_ms = 0.0;
    int false_merges = 0; // user lights whose records belong to two or more world lights
    // With the true rows: records merged with their light's first record at a rotation off the
    // truth by more than a quarter turn (the half turn of the tube picked wrong): a jump
    // between them would turn the robot round.
    int wrong_half_turns = 0;
    // With the robot map: one entry per user light of several records ("merged", with each
    // record's world light and whether they agree) and per world light left as several user
    // lights ("missed"); the report's `user_map.merges`.
    nlohmann::ordered_json merges = nlohmann::ordered_json::array();
};

// Returns the figures of a user map against the world (evaluation only: reads `truth`);
// `robot`, when given, is the map the user map was made from: its records' truth gives
// false merges and the `merges` list; `truthRows`, the true pose of each of its trajectory
// rows, gives wrong half turns.
UserMapFigures evaluateUserMap(const UserMap& map, const World& world, double timeMs,
                               const RobotMap* robot = nullptr,
                               const std::vector<Pose2>* truthRows = nullptr);

// Returns the figures as the report's `user_map` object.
nlohmann::ordered_json toJson(const UserMapFigures& figures);

} // namespace waymark
