#pragma once

#include "topo/corridor_features.hpp"

#include <optional>

namespace waymark {

// Returns the nearest object standing between the side walls within look_ahead with the
// corridor seen going on beside it (farther points or no return inside the walls, so a front
// wall, which spans the corridor, is none); nothing without the walls' frame in `walls` (the
// features of the same curve). `columns`, when given, receives the curve columns it covers.
std::optional<ObstacleAhead> findObstacle(const DepthCurve& curve, const CorridorObservation& walls,
                                          const ObstacleParams& params = {},
                                          std::pair<int, int>* columns = nullptr);

// Marks columns [first, last] of the curve unseen, and the unmeasured (filled) columns next to
// them, whose values were taken from the object.
void maskColumns(DepthCurve& curve, int first, int last);

} // namespace waymark
