#pragma once

// Automatic learning through a door: where a robot that walked from a room back out through
// the door should stand to read codes of both sides, so that the room is fixed to the rest of
// the map by code positions rather than by the walk alone.

#include "markers/marker_map.hpp"

#include <Eigen/Core>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace waymark {

struct LinkSpotParams {
    double view_distance_m = 2.5;           // a code is readable within this distance ...
    double min_range_m = 0.3;               // ... and beyond this one ...
    double view_angle = 0.7853981633974483; // ... and this angle off its face (pi/4)
    // The robot knows no wall: the door is taken as a gap this wide either side of where the
    // walk crossed it, in the wall of a mapped code beside it (within wall_code_m, its face
    // along the walk), else in a wall square to the walk.
    double door_half_m = 0.3;
    double wall_code_m = 1.5;
    std::vector<double> away_m = {0.35, 0.6, 0.9};                        // spots off the wall ...
    std::vector<double> along_m = {0.0, 0.3, -0.3, 0.6, -0.6, 0.9, -0.9}; // ... and along it
    // A spot is walked to from the nearest stop this far from the door's wall (jambs included)
    // by way of the point approach_m straight out from it: walked at head on, the wall stands
    // ahead of the sonars, which find the way free, and not beside it, which they would hear.
    double stop_clear_m = 0.25;
    double approach_m = 0.5;
};

// One stop of the walk out of the room: where the map puts it and the codes it read.
struct LinkStop {
    std::string name;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    std::set<std::string> codes;
};

struct LinkSpot {
    Eigen::Vector2d spot = Eigen::Vector2d::Zero();
    Eigen::Vector2d approach = Eigen::Vector2d::Zero(); // straight out from it, walked through
    std::string near_stop;                 // the stop nearest the approach, on its side of the door
    std::vector<std::string> room, others; // the codes expected readable there, either side
    double gap_margin_m = 0.0; // its lines of sight through the door pass this far inside the gap
};

// Returns the spots either side of the door that read more codes than the best stop, at least
// one of the room's (`room`) and one beyond the door (read there by a stop, or mapped past the
// door's wall), best first (most codes, then the widest gap margin in 5 cm steps, then the
// shortest walk from its stop); each is walked
// to from the nearest stop on its side clear of the wall, through its approach. `stops` run from
// the room out, in the order walked, and `codes` are the map's. Empty when a stop already read
// three codes of both sides together, or no door shows between the stops (none reads only the
// room's codes before one reads the rest's).
std::vector<LinkSpot> findLinkSpots(const std::vector<LinkStop>& stops,
                                    const std::set<std::string>& room,
                                    const std::map<std::string, MappedCode>& codes,
                                    const LinkSpotParams& params = {});

} // namespace waymark
