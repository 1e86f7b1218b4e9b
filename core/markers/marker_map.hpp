#pragma once

#include "geometry/pose2.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace waymark {

// The learned map of the markers modality (paper §III-B): local maps, one per observation
// point, joined into one or more global maps through codes seen from two points.

// A code as an observation point saw it: planar pose (centre on the floor plane, face yaw)
// in the frame of the map that holds it, averaged over `samples` images.
struct MappedCode {
    std::string label;
    Pose2 pose;                // x, y of the centre; theta = direction the printed face looks at
    double height_m = 0.0;     // centre above the floor
    double size_m = 0.0;       // printed side
    double corner_sd_px = 0.0; // corner spread over the averaged images (the confidence index)
    int samples = 0;           // images averaged
};

// An action the operator attached near a point of a map ("open the door", "say hello").
struct Annotation {
    std::string text;
    Eigen::Vector2d position = Eigen::Vector2d::Zero(); // in the frame of the map holding it
};

// Codes seen from one observation point, in the robot's body frame at that point (the point
// is the origin, facing +x).
struct LocalMap {
    std::string observation_point; // operator's name, or "P<n>" when automatic
    // The point the robot walked here from in a straight line (automatic learning): the way
    // between them is free. Empty when the operator brought the robot.
    std::string walked_from;
    // This point's pose in walked_from's frame by dead reckoning (automatic learning, set when
    // the point shares no code with the map: past a door the robot sees only the new room).
    // The map is joined through it then, with odometry's uncertainty.
    std::optional<Pose2> walked_pose;
    std::vector<MappedCode> codes;
    std::vector<Annotation> annotations;
};

// How one local map was attached to a global map: `to`'s point placed through code `code`, seen
// from `from`'s point too (the shared code closest to the two points).
struct MapJoin {
    std::string from, to, code;
    bool walked = false; // joined by `to`'s or `from`'s walked_pose instead (code empty)
};

// Local maps joined rigidly: every observation point's pose and every code in one frame (the
// frame of the first local map joined).
struct GlobalMap {
    int id = 0;
    std::map<std::string, Pose2> observation_points; // name -> pose in this map
    std::map<std::string, MappedCode> codes;         // label -> code in this map
    std::vector<Annotation> annotations;
    // Observation-point pairs that see a common code.
    std::vector<std::pair<std::string, std::string>> links;
    // Pairs the robot walked between in a straight line (walked_from): where it can go. When
    // a map has any, they are the navigation graph's edges (a link may cross a wall); otherwise
    // the links are.
    std::vector<std::pair<std::string, std::string>> passages;
    std::vector<MapJoin> joins; // the spanning tree the points were placed with
};

// Everything learned: local maps as measured, and the global maps assembled from them.
struct MarkerMap {
    std::vector<LocalMap> local_maps;
    std::vector<GlobalMap> global_maps; // rebuilt whenever a local map is added or removed
};

} // namespace waymark
