#pragma once

#include "markers/marker_map.hpp"

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// The shared code through which two local maps are joined: the one closest to the two
// observation points (minimal sum of its distances to them, paper §III-B), with that sum.
struct SharedCode {
    std::string label;
    double distance_sum_m = 0.0;
};

// Returns the code seen in both local maps that is closest to their observation points, or
// nothing when they share no code.
std::optional<SharedCode> closestSharedCode(const LocalMap& a, const LocalMap& b);

// Returns the pose of local map `b`'s observation point in `a`'s frame, joined through code
// `label` seen in both (b's code placed exactly on a's).
Pose2 joinThroughCode(const LocalMap& a, const LocalMap& b, const std::string& label);

// Returns `b`'s observation point in `a`'s frame from the positions of the codes both read (a
// rigid fit), when two of them are at least `min_spread_m` apart; nothing otherwise. A code's
// position is read to a centimetre or two, its face often not: a small code's face flips to its
// mirror, twice the view angle off (office-wing seed 14 had mirrored faces at 8 of its 23
// points), and a join through one face turns everything beyond it by as much. The least-squares
// map starts from these joins.
std::optional<Pose2> joinThroughCodePositions(const LocalMap& a, const LocalMap& b,
                                              double min_spread_m);

// How the points of a global map are placed: along the spanning tree alone (each point through
// one shared code), or that refined by least squares over every shared code (map_adjustment).
enum class GlobalMapMethod { SpanningTree, LeastSquares };

// Returns the global maps of a set of local maps: local maps sharing a code are joined, also
// through others; each connected group is one global map in the frame of its first local map
// (order of `local_maps`). Pairs are joined along a minimum spanning tree whose edge weight is
// the closest shared code's distance sum, so every point is placed through the most reliable
// joins. A code seen from several points keeps the estimate of the nearest point (its
// measurement is the most accurate; averaging would mix in the far ones). With LeastSquares
// (the default) that placement is the start of adjustGlobalMap: then a code seen from several
// points is where all its measurements, weighted by distance, put it. A local map with a
// walked_pose that shares no code with its walked_from joins through that pose, after every
// code join (it is the least certain). Throws std::invalid_argument when two local maps have
// the same observation-point name.
std::vector<GlobalMap> assembleGlobalMaps(const std::vector<LocalMap>& local_maps,
                                          GlobalMapMethod method = GlobalMapMethod::LeastSquares);

} // namespace waymark
