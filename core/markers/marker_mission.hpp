#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>

namespace waymark {

// A markers-modality mission (docs/formats.md, "Marker mission"): walk to a destination given
// in the frame of one global map of the robot's marker map. The robot plans its own path over
// the observation points, so the mission names only where to go.
struct MarkerMission {
    std::string name;
    int global_map = 0;                                    // GlobalMap::id
    Eigen::Vector2d destination = Eigen::Vector2d::Zero(); // metres, in that map's frame
};

inline constexpr const char* kMarkerMissionFormat = "waymark-marker-mission";

// Returns the mission as its file object.
nlohmann::ordered_json markerMissionToJson(const MarkerMission& mission);

// Returns the mission of a parsed file object; `source` names it in messages. Throws
// InputError naming the JSON pointer of the first bad field.
MarkerMission parseMarkerMission(const nlohmann::ordered_json& j, const std::string& source);

} // namespace waymark
