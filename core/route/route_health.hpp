#pragma once

#include "lights/robot_map.hpp"
#include "route/route.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <vector>

namespace waymark {

// The robot corrects its odometry only at mapped lights; between them it drives blind, and the
// paper's robot kept its way "as long as the distance between each landmark was small enough
// (typically less than 10 m for 2.5 m width corridors)" (ceiling-lights-user-map.txt §6).
struct RouteHealthParams {
    double corridor = 1.0;   // m: a light this far or closer from a segment's line is passed
    double gap_limit = 10.0; // m: a longer stretch without a passed light earns a warning
};

// How well one segment step of a mission is covered by mapped lights.
struct SegmentHealth {
    size_t segment = 0;    // 0-based among the mission's segment steps
    size_t step = 0;       // 0-based index in mission.steps
    double length = 0.0;   // m
    int lights_passed = 0; // light records within `corridor` whose projection is on it
    // m: longest stretch without a light ending on this segment (start, between lights, end);
    // a segment that goes on from the previous one (same point, no jump) counts the blind
    // metres it brings along
    double longest_gap = 0.0;
    bool warning = false; // longest_gap > gap_limit
};

// The check of a whole mission, segment by segment in driving order.
struct RouteHealth {
    std::vector<SegmentHealth> segments;
    double max_gap = 0.0; // m: the longest gap of any segment (0 without segments)
    double gap_limit = 0.0;
    double corridor = 0.0;

    // Returns the number of segments whose warning flag is set.
    int warnings() const;
};

// Returns, for each segment step of `mission`, the light records of `robot` it passes and its
// longest stretch without one. A segment that names its landmarks (`lights`) passes only those
// records, as the robot looks for no others there; one that names none passes any record.
// Throws std::invalid_argument when corridor < 0 or gap_limit <= 0 (or either is not finite).
RouteHealth checkRouteHealth(const Mission& mission, const RobotMap& robot,
                             const RouteHealthParams& params = {});

// Returns the check as the mission file's optional `report` object (docs/formats.md, Mission).
nlohmann::ordered_json routeHealthToJson(const RouteHealth& health);

} // namespace waymark
