#pragma once

#include "markers/marker_map.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace waymark {

// Returns the marker map as its file object (docs/formats.md, "Marker map").
nlohmann::ordered_json markerMapToJson(const MarkerMap& map);

// Returns the marker map of a parsed file object; `source` names it in messages. When
// "global_maps" is absent they are assembled from the local maps. Throws InputError naming the
// JSON pointer of the first bad field.
MarkerMap parseMarkerMap(const nlohmann::ordered_json& j, const std::string& source);

// Reads a marker map file. Throws InputError.
MarkerMap loadMarkerMap(const std::string& path);

// Writes a marker map file atomically (temporary file, then rename).
void saveMarkerMap(const MarkerMap& map, const std::string& path);

} // namespace waymark
