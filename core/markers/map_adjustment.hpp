#pragma once

#include "markers/marker_map.hpp"

#include <vector>

namespace waymark {

// How much a local map's code measurement is trusted (map_adjustment): position noise grows
// with the code's distance from the observation point, faster along the line of sight than
// across it (a small code's range comes from its apparent size, its bearing from where it is in
// the image); the face direction is the least certain part of a code's pose.
struct MapAdjustmentParams {
    double position_sd_m = 0.004;      // at the point
    double range_sd_per_m = 0.012;     // along the line of sight, more per metre of distance
    double lateral_sd_per_m = 0.004;   // across it
    double angle_sd_rad = 0.04;        // the face direction, seen obliquely
    double frontal_angle_sd_rad = 0.2; // more per metre beyond frontal_from_m (at most 1.5 m)
    double frontal_from_m = 1.5;       // for a face seen head-on from farther than this,
    double frontal_view_rad = 0.15;    // fading as the view turns from head-on (e-fold)
    double face_agreement_rad = 0.06;  // two measured faces this close are of one solution
    double face_outlier_sd = 3.0;      // a face misfit this many sd off weighs half (Cauchy)
    // A walked_pose (dead reckoning between two points): its position and heading noise. A
    // worn humanoid turns up to 0.1 rad off per move and walks 12 % short; weighed tighter, a
    // walk turned the faces' joins (re-assembling the automatic samples' maps: two-rooms-auto
    // seed 13 from 7.0 to 3.8 cm, seed 11 from 1.9 to 1.2; seed 12 from 1.2 to 1.5).
    double walked_sd_m = 0.05;
    double walked_sd_per_m = 0.2;
    double walked_heading_sd_rad = 0.15;
    int max_iterations = 20;
    double tolerance = 1e-9; // stop when the step's squared norm is below
};

// Refines `map` (assembled from `locals`, each point placed along a spanning tree) by weighted
// least squares over every code seen from two or more of its observation points: the points'
// poses (the first of `locals` in the map held fixed) and those codes' poses minimise the
// misfit of every measurement (Gauss-Newton); a walked_pose between two of its points is a
// measurement too (it holds the angle of a point joined through one code's face). Codes seen once
// are placed from their point. Returns the root-mean-square position misfit after adjustment (m), 0
// with nothing to adjust.
double adjustGlobalMap(GlobalMap& map, const std::vector<LocalMap>& locals,
                       const MapAdjustmentParams& params = {});

} // namespace waymark
