#pragma once

#include "lights/robot_map.hpp"
#include "lights/user_map.hpp"
#include "route/route.hpp"

#include <nlohmann/json_fwd.hpp>

#include <vector>

namespace waymark {

// Returns a GeoJSON FeatureCollection of the user map in the Nav2 route-graph convention: every
// user light a Point feature with integer `id` (and `name`), every corridor between lights
// driven one after the other a LineString with `id`, `startid`, `endid` (both directions, as
// Nav2 edges are directed), and every route a LineString with a `route` property. Coordinates
// are the user map's metres (a local frame, not WGS84).
nlohmann::ordered_json exportGeoJson(const RobotMap& robot, const UserMap& user,
                                     const std::vector<Route>& routes);

} // namespace waymark
