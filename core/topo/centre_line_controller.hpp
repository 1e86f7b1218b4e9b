#pragma once

#include "topo/corridor_features.hpp"

#include <utility>

namespace waymark {

// Gains of the centre-line controller (Remark 1). The defaults damp the lateral motion at
// 0.4 m/s (poles of s^2 + k_heading s + speed k_offset, about critically damped).
struct CentreLineParams {
    double speed = 0.4;         // m/s, cruising
    double k_offset = 0.8;      // rad/s per m of lateral offset
    double k_heading = 1.2;     // rad/s per rad of heading error
    double max_turn_rate = 0.6; // rad/s
    double slow_distance = 1.5; // m: below this front distance the speed ramps down...
    double stop_distance = 0.4; // m: ...to 0 here
};

// Returns (v m/s, w rad/s, + turning left) that brings the robot onto the centre line between
// the side walls and along the corridor axis: w = -(k_offset * offset + k_heading * heading),
// each term only when known, clamped to max_turn_rate; straight ahead at speed when neither is
// known; v ramps down as the front wall comes within slow_distance.
std::pair<double, double> centreLineCommand(const CorridorObservation& obs,
                                            const CentreLineParams& params = {});

} // namespace waymark
