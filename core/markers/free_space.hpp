#pragma once

#include "markers/marker_map.hpp"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <optional>
#include <utility>
#include <vector>

namespace waymark {

// The floor the robot's own images showed to be open, in a global map's frame: the robot's
// footprint at each observation point; two codes read from one point on one wall (same face, same
// plane) bound a triangle with that point that is clear up to the wall; two nearby points that read
// the same codes on both sides of the line between them see each other across clear floor. The
// union of those triangles, and of the swaths the robot's body swept walking between two points
// (map passages, automatic learning), is the floor known free; everything else is treated as a
// wall. It is how the planner knows a room from a corridor without a floor plan.
struct FreeSpace {
    Eigen::Vector2d origin = Eigen::Vector2d::Zero(); // map position of cell (0, 0)'s corner
    double cell_m = 0.05;
    cv::Mat clearance; // CV_32F, metres from each cell to the nearest cell not known free
};

struct FreeSpaceParams {
    double cell_m = 0.05;
    double same_wall_angle = 0.35;    // rad: two faces this parallel can be on one wall
    double same_wall_offset_m = 0.08; // and each this close to the other's plane
    double max_chord_m = 4.0;         // wall stretches longer than this are not assumed whole
    double max_pair_m = 3.0;          // two points farther apart are not joined by what both saw
};

// Builds the free floor of global map `g` from what each of its observation points saw
// (`map.local_maps`, codes placed where `g` has them). Empty clearance when `g` has no point.
FreeSpace freeSpaceOf(const MarkerMap& map, const GlobalMap& g, const FreeSpaceParams& p = {});

// Returns the clearance (m) at `p`: 0 outside the known free floor.
double clearanceAt(const FreeSpace& f, const Eigen::Vector2d& p);

// Returns the smallest clearance along the segment a-b (sampled every cell).
double segmentClearance(const FreeSpace& f, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

// True when a robot needing `clearance_m` can walk straight from a to b: both ends are on the
// known free floor and every point of the segment has that clearance, or within 0.6 m of an
// end at least `end_clearance_m` rising to it (the robot's body leaving a door point); the
// clearance counts from cell centres with one cell's grace, so up to 1.5 cells (7.5 cm) less
// room is accepted.
bool segmentIsFree(const FreeSpace& f, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   double clearance_m, double end_clearance_m = 0.15);

// The pairs of observation points of `g` (indices in name order) joined by a free segment
// (segmentIsFree): the part of planThroughFreeSpace's graph that does not move with the robot.
std::vector<std::pair<size_t, size_t>> freePointEdges(const FreeSpace& f, const GlobalMap& g,
                                                      double clearance_m);

// The shortest way from `from` to `to` over straight free segments (segmentIsFree) through
// observation points of `g` (a visibility graph, Dijkstra): the corners after `from`, ending
// with `to`. `from` or `to` with no free segment to anything is joined straight to its nearest
// observation point (as the point graph joins them); such a `to` also to `from` when `from` is
// no farther from it than that point. `point_edges`, when given, are
// freePointEdges(f, g, clearance_m) made once. Nothing when the free floor does not join them.
std::optional<std::vector<Eigen::Vector2d>>
planThroughFreeSpace(const FreeSpace& f, const GlobalMap& g, const Eigen::Vector2d& from,
                     const Eigen::Vector2d& to, double clearance_m,
                     const std::vector<std::pair<size_t, size_t>>* point_edges = nullptr);

} // namespace waymark
