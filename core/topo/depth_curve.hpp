#pragma once

#include "topo/depth_frame.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace waymark {

// How a depth frame becomes one depth curve (paper §III-A and §V).
struct DepthCurveParams {
    int band_rows = 9;             // rows around the optical centre row combined per column
    double lowess_fraction = 0.03; // LOWESS window, as a fraction of the image width
    int lowess_iterations = 2;     // LOWESS robustifying passes (bisquare); they keep edges sharp
    int max_gap_columns = 24;      // wider gaps stay invalid rather than invent a surface
    double edge_jump = 0.05; // a relative depth step between neighbours taken for an occlusion edge
};

// One point per image column in the camera's horizontal plane (eq. 5): x to the right, z forward,
// metres. `measured`: the sensor gave a value in the band; `valid`: measured or filled by
// interpolation, so x and z hold a point (they are 0 where not valid).
struct DepthCurve {
    std::vector<double> x, z;
    std::vector<char> measured, valid;
};

// Returns the frame's depth curve: per column the median of the non-zero depths in the band of
// rows around cy present in the frame, gaps up to max_gap_columns filled by linear interpolation,
// then LOWESS smoothing, then eq. 5. Filling and smoothing act on inverse depth: a planar wall's
// inverse depth is affine in the column (so both leave walls exact) and a structured-light
// sensor's noise is about uniform in it. Occlusion edges (steps over edge_jump) stay sharp: a gap
// at one is filled with the far side (a sensor's shadow falls on the background) and LOWESS
// smooths each side on its own, so an outlet's near edge is not smeared into a ramp.
DepthCurve extractDepthCurve(const DepthFrame& frame, const DepthCurveParams& params = {});

// Returns per column the median of the non-zero depths over the band of `bandRows` rows centred
// on the optical centre row (clipped to the rows the frame holds); 0 where none.
std::vector<double> bandMedianDepths(const DepthFrame& frame, int bandRows);

// Fills interior runs of invalid entries no longer than `maxGap` by linear interpolation between
// their valid neighbours and marks them valid; leading/trailing runs stay invalid. With
// `edgeRatio` > 0, a gap whose (positive) neighbours differ by more than that ratio is filled with
// the smaller one instead (for inverse depth: the background). Returns the number filled.
int fillGaps(std::vector<double>& values, std::vector<char>& valid, int maxGap,
             double edgeRatio = 0.0);

// Returns the LOWESS smoothing of (xs, ys), xs ascending: at each x a linear fit weighted by the
// tricube of the distance over the `window` nearest points, then `iterations` robust refits with
// bisquare weights on the residuals (Cleveland 1979). A line comes back unchanged.
std::vector<double> lowess(const std::vector<double>& xs, const std::vector<double>& ys, int window,
                           int iterations);

// Eq. 6: the corridor's half width L_c = d_min sin(theta) for a robot on the centre line, where
// `dMin` is the smallest range measured at the edge of the view — a ray length (Euclidean
// distance), not z-depth (for z-depth use z tan(theta)) — and `halfFov` theta.
double halfWidthFromMinDepth(double dMin, double halfFov);

// Returns each column's ray slope x/z as (slope, intercept) with x/z = slope * u + intercept,
// recovered from the first and last valid points (eq. 5 is exact); nothing with fewer than two.
std::optional<std::pair<double, double>> columnRayModel(const DepthCurve& curve);

} // namespace waymark
