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

// What one depth curve says about the corridor ahead. Distances are along the corridor axis from
// the camera; the features are 1 (an outlet), 0 (none) or -1 (not confidently observed).
struct CorridorObservation {
    FeatureVector features{-1, -1, -1};                           // left, front, right
    double half_width = std::numeric_limits<double>::quiet_NaN(); // L_c, m
    std::optional<double> lateral_offset; // camera left of the corridor's centre line, m (+: left)
    std::optional<double> heading_error;  // heading minus the corridor axis, rad (+: turned left)
    std::optional<double> front_distance; // D_f: the front wall ahead; none seen in range: nothing
    std::optional<OutletPattern> left, right; // nearest outlet-like pattern per side (door too)
    std::optional<double> junction_distance;  // the upcoming junction's centre, m
};

// Everything observeCorridor needs.
struct ObservationParams {
    DepthCurveParams curve;
    SegmentationParams segmentation;
    FeatureThresholds thresholds;
    double max_range = 8.0; // m: points farther along the optical axis count as unseen
};

// Returns the features of §III-B.3 from a curve and its spans (segmentCurve): a side is 1 for a
// pattern (0,-1,1) (mirrored on the right) at least omega^H wide, 0 when its wall is seen without
// a gap of omega^L over the upcoming junction's z-range (the nearest wide outlet, else up to the
// front wall, else up to omega_f^H1), else -1; front by D_f and the thresholds. Whatever the view
// cannot show confidently is -1: a wrong confident feature would rule the true class out.
CorridorObservation extractFeatures(const DepthCurve& curve, const std::vector<CurveSpan>& spans,
                                    const FeatureThresholds& thresholds = {},
                                    double maxRange = 8.0);

// Returns extractFeatures(segmentCurve(extractDepthCurve(frame))) with the given parameters.
CorridorObservation observeCorridor(const DepthFrame& frame, const ObservationParams& params = {});

} // namespace waymark
