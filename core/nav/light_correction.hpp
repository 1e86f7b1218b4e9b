#pragma once

#include "lights/light_detector.hpp"
#include "lights/robot_map.hpp"

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// How far a light's measurement may lie from the estimate. Odometry error grows with the
// distance driven since the last correction (heading error with its square root, lateral
// error faster), so the gate widens with it, up to half the closest spacing of lights worth
// telling apart.
struct GateParams {
    double distance = 0.8;         // m, right after a correction
    double distance_per_m = 0.25;  // m of gate per metre driven without a correction
    double max_distance = 2.2;     // m: under half the spacing of lights (4-10 m)
    double angle = 0.35;           // rad, right after a correction
    double angle_per_m = 0.12;     // rad per metre driven without a correction
    double angle_per_map_m = 0.12; // rad per metre of map between the record the estimate was
                                   // last fixed on and the one sought: the learning drive's
                                   // heading drifted over it too (outback at 2 %: 0.41 rad
                                   // between two records 4 m apart, seen 0.74 rad off)
    double max_angle = 1.2;        // rad: beyond this the heading's half-turn becomes ambiguous
    double partial_along = 0.6;    // m more for a tube cut by the frame: its seen centroid may
                                   // lie half a tube length from the tube\'s centre
    double edge_gain = 0.6;        // share of an edge sighting's offset taken (position only)
};

// The gate in force after `sinceFixMetres` of driving without a correction.
struct Gate {
    double distance = 0.0, angle = 0.0;
};

// Returns the gate after `sinceFixMetres` metres driven since the last correction, seeking a
// record `mapSpanMetres` away in the map from the record of that correction.
Gate correctionGate(const GateParams& params, double sinceFixMetres, double mapSpanMetres = 0.0);

// What became of one detected light.
enum class MatchVerdict { Accepted, OutsideGate, Ambiguous, NoCandidate };

// Returns "accepted", "outside-gate", "ambiguous" or "no-candidate".
const char* toString(MatchVerdict verdict);

struct LightMatch {
    MatchVerdict verdict = MatchVerdict::NoCandidate;
    std::optional<size_t> record;    // the candidate whose light the detection is (or the nearest)
    Pose2 measured;                  // the robot pose that record and the detection imply
    double distance = 0.0;           // |measured - estimate|, m
    double angle = 0.0;              // heading difference, rad
    std::optional<size_t> runner_up; // an ambiguous second candidate
};

// Associates a detected light with one of `candidates` (map light records) as paper §5 needs
// it: each candidate gives the robot pose it implies (the half-turn resolved toward the
// estimate's heading); the nearest to the estimate is taken when it lies inside `gate` and no
// other candidate is nearly as near (within `ambiguity` metres of it).
LightMatch matchLight(const LightDetection& detection, const Pose2& estimate, const RobotMap& map,
                      const std::vector<size_t>& candidates, const CameraIntrinsics& camera,
                      const Gate& gate, double ambiguity = 1.0);

// As matchLight, with each candidate's pose given (`landmarks`: record index and the pose to
// measure against) instead of read from the map.
LightMatch matchLandmark(const LightDetection& detection, const Pose2& estimate,
                         const RobotMap& map,
                         const std::vector<std::pair<size_t, Pose2>>& landmarks,
                         const CameraIntrinsics& camera, const Gate& gate, double ambiguity = 1.0);

// Associates the seen part of a tube cut short by the frame's border (its centroid, no axis)
// with one of `candidates`: each implies a robot position at the estimate's heading (the
// candidate's centre put where the seen part is, which under-corrects: the centre lies further
// out); the nearest is taken as matchLight does. The match's heading is the estimate's.
LightMatch matchEdge(const Eigen::Vector2d& centroidPx, const Pose2& estimate, const RobotMap& map,
                     const std::vector<size_t>& candidates, const CameraIntrinsics& camera,
                     const Gate& gate, double ambiguity = 1.0);

// Returns the pose a partial view of a tube (cut by the frame's border) supports: `measured`'s
// heading, and `estimate`'s position moved toward `measured` only across the tube's axis
// (direction `axisTheta` in the map); along the axis the cut view says nothing.
Pose2 acrossAxisOnly(const Pose2& estimate, const Pose2& measured, double axisTheta);

} // namespace waymark
