#pragma once

#include "markers/marker_map.hpp"

#include <Eigen/Core>

#include <string>

namespace waymark {

// Edits of a MarkerMap. Each keeps the global maps assembled from the local maps (paper
// §III-B: a new global map whenever a local map is learned or deleted).

// Adds `local` (replacing a local map of the same observation point) and rebuilds the global
// maps.
void addLocalMap(MarkerMap& map, LocalMap local);

// Removes the local map of observation point `name` and rebuilds the global maps; returns
// false (map unchanged) when there is none.
bool removeLocalMap(MarkerMap& map, const std::string& name);

// Rebuilds map.global_maps from map.local_maps.
void rebuildGlobalMaps(MarkerMap& map);

// Attaches an action at `position` (metres, in global map `global_map_id`'s frame) to the
// nearest observation point of that map, so it survives rebuilds; returns that point's name,
// or an empty string when the global map does not exist or has no point.
std::string addAnnotation(MarkerMap& map, int global_map_id, const std::string& text,
                          const Eigen::Vector2d& position);

} // namespace waymark
