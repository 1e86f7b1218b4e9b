#pragma once

#include "lights/robot_map.hpp"
#include "lights/user_map.hpp"

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace waymark {

// Two robot-map light records of one physical light: the extremities of a cycle.
struct CyclePair {
    std::string first, second;
};

struct LoopClosingParams {
    int max_half_turns = 4;          // p is searched in [-max, max] ...
    double max_heading_drift = 0.05; // ... where |heading change| <= this * cycle length (rad/m)
    double merge_distance = 1.0;     // instances closer than this after closing are one light
    double merge_angle = 0.35;       // ... and oriented alike within this (rad, modulo pi)
    double dead_end_width = 1.5;     // a cycle enclosing less mean width than this is out-and-back
    double dead_end_arc_tolerance = 1.2; // m: a dead end's records pair when their distances
                                         // from the turn (odometry arc length) agree this well
    double dead_end_angle = 0.6;         // rad: ... and their orientations seen from the robot
                                         // (modulo pi) agree this well
    double leg_turn = 1.0;               // rad: records of a leg driven twice pair only when the
                                         // robot had turned alike since leaving the leg's start
    double leg_turn_per_sqrt_m = 0.15;   // ... plus this per sqrt(m) from the start: the two
                                         // passes' heading walks (grid at 1.5 %: a record 15 m
                                         // along had drifted 0.94 rad apart, left a duplicate)
    double turn_around_angle = 2.6;      // rad of heading change within ...
    double turn_around_length = 3.0;     // ... this arc length (m) is the robot turning round
};

// Returns whether the cycle between trajectory rows s and e of `map` is out and back: the robot
// turns round (turn_around_angle within turn_around_length of odometry arc) near the middle of
// the cycle's arc length. `arc` holds the odometry arc length of every row. Unlike the area a
// cycle encloses after closing, this holds at any heading drift. `inner` are closed cycles
// (row spans, disjoint) inside this one: the cycle is seen as if they were not driven, each
// one and the turn_around_length of rows before and after it taken out, so that one step of
// no length leads from the heading entering it to the heading leaving it. A turn round at
// the end of a spur inside a loop is the spur's, not the loop's. `heading`, when given, holds
// every row's heading with the inner cycles closed: the step over one is then free of the
// drift gathered inside it (a 120 degree corner after a 44 m spur at 1 % read 2.63 rad).
bool turnsAroundHalfway(const RobotMap& map, const std::vector<double>& arc, size_t s, size_t e,
                        const LoopClosingParams& params = {},
                        const std::vector<std::pair<size_t, size_t>>& inner = {},
                        const std::vector<double>* heading = nullptr);

// Returns the cycles implied by the operator's crossing labels: every record of a label after
// the first pairs with the label's previous record.
std::vector<CyclePair> cyclesFromCrossings(const RobotMap& map);

// Returns the user map of paper §4.1.2: cycles are sorted in the order they were driven (by the
// row of their later extremity) and closed one by one, first spreading the heading error along
// the cycle (eq. 1, the half-turn count p chosen by the smallest remaining offset), then
// removing the remaining offset by scaling positive and negative x and y components apart
// (eq. 2). Rows of closed cycles are marked: later cycles move them only rigidly. Dead-end
// loops merge their lights in reverse order, pairing records at mirrored odometry distances
// from the turn; any instances left coinciding are merged too.
// Throws std::invalid_argument naming a pair that is not two records of the map.
UserMap closeLoops(const RobotMap& map, const std::vector<CyclePair>& pairs,
                   const LoopClosingParams& params = {});

// --- The two steps on their own, on a chain of points (exposed for tests and benchmarks).

// Result of closing one chain of points.
struct ChainClosure {
    int p = 0;
    double rotation = 0.0; // total heading change K * l
    double offset = 0.0;   // |residual| removed by eq. 2
    Pose2 suffix;          // the rigid motion that keeps rows after e attached to the end
};

// Closes the chain points[s..e] so that its end lands on `target` (a function of the rotation
// applied at the end, as the target depends on the corrected end heading), rotating free
// segments by eq. 1 with K = (thetaS - thetaE + p pi) / l and scaling them by eq. 2. Segments
// whose both ends are in `locked` are only rotated rigidly by the running angle. Rows after e
// are moved rigidly with the end. `heading` holds each row's heading and is updated alike.
// Returns nullopt when the free segments cannot absorb the offset.
struct ChainInput {
    std::vector<Eigen::Vector2d>* points;
    std::vector<double>* heading;
    const std::vector<char>* locked;
    size_t s, e;
    double thetaS, thetaE; // orientations of the extremity lights, modulo pi
    double maxDriftPerMetre = 0.05;
    bool moveSuffix = true; // false: leave rows after e alone, the caller applies `suffix`
    double maxWalkPerSqrtMetre = 0.3; // ... and <= this * sqrt(cycle length): three standard
                                      // deviations of the heading walk at 2 % odometry noise
    double phaseEvidence = 0.5;       // another half-turn count than the least rotation's is taken
                                      // only when it leaves under this share of its end offset
};
std::optional<ChainClosure>
closeChain(const ChainInput& in, int maxHalfTurns,
           const std::function<Eigen::Vector2d(double endRotation)>& targetForRotation);

} // namespace waymark
