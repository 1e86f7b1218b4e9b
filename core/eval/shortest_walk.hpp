#pragma once

#include "sim/code_placement_world.hpp"

#include <Eigen/Core>

#include <optional>

namespace waymark {

// Returns the length of the shortest walk from `from` to `to` through `site`'s reachable
// places: steps of at most `reach` metres between places (and from the two ends to places)
// that cross no wall, so the walk goes through doors. Nothing when no such walk joins them.
// The theoretical path a run's length is compared with in a building of rooms, where the
// straight line runs through walls (evaluation only).
std::optional<double> shortestWalk(const PlacementSite& site, const Eigen::Vector2d& from,
                                   const Eigen::Vector2d& to, double reach = 0.8);

} // namespace waymark
