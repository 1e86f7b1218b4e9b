#pragma once

#include "topo/depth_curve.hpp"

#include <vector>

namespace waymark {

// The discrete slope of the curve's x over the column index (paper §III-B.2).
enum class Slope : int { Falling = -1, Flat = 0, Rising = 1 };

// Columns first..last (inclusive, all valid) of one slope.
struct CurveSpan {
    int first = 0, last = 0;
    Slope slope = Slope::Flat;
};

struct SegmentationParams {
    double flat_angle = 0.17;     // rad (~10°): tangents this close to the corridor axis are Flat
    double min_chord = 0.15;      // m: the tangent's baseline, long enough to ride over noise
    int max_half_window = 12;     // columns each side at most for that baseline
    int min_span_columns = 5;     // a span shorter than this (and than min_span_length) is noise
    double min_span_length = 0.1; // m, end to end
    double max_axis_angle = 0.6;  // rad: wall directions searched within this of the optical axis
    double edge_jump = 0.05;      // relative depth step between neighbours: an occlusion edge
};

// The curve in the corridor's frame: z along the corridor axis, x across it (right positive),
// both through the camera; entries of invalid columns are 0.
struct AlignedCurve {
    std::vector<double> z, x;
};

// Returns the direction of the corridor axis in the camera's (z, x) plane, atan2(x, z) in rad
// (positive: the corridor runs to the right of the optical axis, i.e. the robot is turned left):
// the dominant tangent direction near the optical axis, which walls parallel to the corridor
// hold over many columns. 0 when the curve has too few valid columns.
double estimateCorridorAxis(const DepthCurve& curve, const SegmentationParams& params = {});

// Returns the curve's points rotated into the frame whose z runs along `axis`.
AlignedCurve alignCurve(const DepthCurve& curve, double axis);

// Returns the spans of the curve (per run of valid columns, in column order) by the slope of its
// tangent in the (z, x) plane measured against the estimated corridor axis: walls parallel to
// the corridor are Flat whatever their distance and the robot's small heading error, a front wall
// Rising. Tangents never reach across an occlusion edge (a depth step over edge_jump); the edge
// itself is a step of x, its two columns Falling or Rising by its sign (the left outlet's near
// edge falls). Short noise spans are merged into their neighbours.
std::vector<CurveSpan> segmentCurve(const DepthCurve& curve, const SegmentationParams& params = {});

// The same against a given axis (rad, as estimateCorridorAxis returns).
std::vector<CurveSpan> segmentCurve(const DepthCurve& curve, double axis,
                                    const SegmentationParams& params);

} // namespace waymark
