#pragma once

#include "topo/corridor_types.hpp"
#include "topo/curve_segmentation.hpp"
#include "topo/depth_curve.hpp"

#include <limits>
#include <optional>
#include <vector>

namespace waymark {

// The paper's eight feature thresholds (§V), metres, then the extractor's own tolerances.
struct FeatureThresholds {
    double front_high1 = 5, front_low1 = 2;   // omega_f^H1, ^L1: front wall, no side outlet
    double front_high2 = 3, front_low2 = 1;   // omega_f^H2, ^L2: front wall behind a side outlet
    double left_high = 1.5, left_low = 0.5;   // omega_l^H, ^L: outlet width / wall gap
    double right_high = 1.5, right_low = 0.5; // omega_r^H, ^L

    // Not the paper's: how far from its level a point still lies on a wall (noise, heading
    // error) across it and along its ray, how much wall must be seen to fix its level, and how
    // deep behind the wall line a pattern must reach to be an outlet (a shallow alcove is none).
    double wall_tolerance = 0.15;
    double wall_depth_tolerance = 0.04; // relative, +5 cm: a wall point's depth along its ray
    double min_wall_support = 0.5;
    double min_outlet_depth = 0.2;
};

// An outlet-like pattern (0, -1, 1) beside a wall, in the corridor frame (eq. 7): it opens at
// z_near, closes at z_far, and is seen reaching `depth` behind the wall line (D_o).
struct OutletPattern {
    double z_near = 0, z_far = 0, depth = 0;
    double width() const { return z_far - z_near; } // W_o
};

// An object standing in the corridor with the corridor seen going on beside it (a box, a
// trolley), in the corridor frame: lateral positions are + left of the centre line.
struct ObstacleAhead {
    double distance = 0.0;          // m along the axis from the camera to its nearest face
    double depth_seen = 0.0;        // m of it seen along the axis (a side face), 0 for a face alone
    double left = 0.0, right = 0.0; // its lateral extent: left > right
    bool passable = false;          // a gap beside it is wide enough for the robot
    double pass_lateral = 0.0;      // where to drive to pass it (the middle of the wider gap)
    double half_width = 0.0;        // the corridor's, as the lateral positions assume
    double camera_lateral = 0.0;    // the camera's place across the corridor then
};

// What one depth curve says about the corridor ahead. Distances are along the corridor axis from
// the camera; the features are 1 (an outlet), 0 (none) or -1 (not confidently observed).
struct CorridorObservation {
    FeatureVector features{-1, -1, -1};                           // left, front, right
    double half_width = std::numeric_limits<double>::quiet_NaN(); // L_c, m
    std::optional<double> lateral_offset; // camera left of the corridor's centre line, m (+: left)
    std::optional<double> heading_error;  // heading minus the corridor axis, rad (+: turned left)
    std::optional<double> left_wall, right_wall; // each side wall's distance from the camera, m
    std::optional<double> front_distance; // D_f: the front wall ahead; none seen in range: nothing
    std::optional<OutletPattern> left, right; // nearest outlet-like pattern per side (door too)
    std::optional<double> junction_distance;  // the upcoming junction's centre, m
    std::optional<ObstacleAhead> obstacle;    // a passable one is left out of the features
};

// How an obstacle is told from the corridor's own walls (findObstacle).
struct ObstacleParams {
    double look_ahead = 6.0;    // m: farther objects are left to the features for now
    double wall_margin = 0.2;   // m inside the side walls where an object counts as standing
    double margin_per_m = 0.04; // m more per m of distance
    double behind = 0.5;        // m: the corridor seen this far beyond it goes on beside it
    int min_columns = 4;        // columns of a face, fewer are noise
    double robot_width = 0.5;   // m
    double clearance = 0.15;    // m wanted on each side of the robot when passing
};

// Everything observeCorridor needs.
struct ObservationParams {
    DepthCurveParams curve;
    SegmentationParams segmentation;
    FeatureThresholds thresholds;
    double max_range = 8.0; // m: points farther along the optical axis count as unseen
    // The corridor's half width measured between both walls before (NaN: unknown): with one
    // wall in view it places the robot across the corridor (rather than assume it centred).
    double corridor_half_width = std::numeric_limits<double>::quiet_NaN();
    ObstacleParams obstacle;
};

// Returns the features of §III-B.3 from a curve and its spans (segmentCurve): a side is 1 for a
// pattern (0,-1,1) (mirrored on the right) at least omega^H wide, 0 when its wall is seen without
// a gap of omega^L over the upcoming junction's z-range (the nearest wide outlet, else up to the
// front wall, else up to omega_f^H1), else -1; front by D_f and the thresholds. Whatever the view
// cannot show confidently is -1: a wrong confident feature would rule the true class out.
// With `knownHalfWidth` (the corridor's, measured before) one wall is enough for the lateral
// offset and the half width; without, one wall gives eq. 6's half width, the robot assumed
// centred.
CorridorObservation
extractFeatures(const DepthCurve& curve, const std::vector<CurveSpan>& spans,
                const FeatureThresholds& thresholds = {}, double maxRange = 8.0,
                double knownHalfWidth = std::numeric_limits<double>::quiet_NaN());

// With one side wall seen (left_wall or right_wall, not both) and the corridor's half width
// known from before, sets half_width and lateral_offset from that wall; otherwise leaves `obs`.
void placeWithKnownWidth(CorridorObservation& obs, double knownHalfWidth);

// Returns extractFeatures(segmentCurve(extractDepthCurve(frame))) with the given parameters;
// a passable obstacle (findObstacle) is cut out of the curve first, so that the features
// describe the corridor behind it, and reported in `obstacle`.
CorridorObservation observeCorridor(const DepthFrame& frame, const ObservationParams& params = {});

} // namespace waymark
