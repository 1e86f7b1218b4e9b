#pragma once

#include "io/world.hpp"
#include "lights/user_map.hpp"

#include <nlohmann/json_fwd.hpp>

namespace waymark {

// The `user_map` section of the scenario report (DESIGN.md §3).
struct UserMapFigures {
    int lights = 0;
    int cycles_closed = 0;
    int dead_ends = 0;
    int duplicate_lights_left = 0; // user lights beyond the first that share one world light
    double rms_error_m = 0.0;      // after the best similarity alignment to the world
    double time_ms = 0.0;
};

// Returns the figures of a user map against the world (evaluation only: reads `truth`).
UserMapFigures evaluateUserMap(const UserMap& map, const World& world, double timeMs);

// Returns the figures as the report's `user_map` object.
nlohmann::ordered_json toJson(const UserMapFigures& figures);

} // namespace waymark
