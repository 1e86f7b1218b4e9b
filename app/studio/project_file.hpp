#pragma once

#include "lights/loop_closing.hpp"
#include "lights/robot_map.hpp"
#include "lights/user_map.hpp"
#include "markers/marker_map.hpp"
#include "route/route.hpp"
#include "topo/topo_map.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace waymark::studio {

// Where the local view looks (saved with the project).
struct ViewSettings {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    Eigen::Vector2d half_size{12.0, 9.0};
    std::optional<std::string> anchor_instance;
};

// The topological map of a project: the map with the node names given in the studio, its id
// on the robot, and the node labels the robot knows it by (mission places are sent in those:
// the robot does not know names given since).
struct ProjectTopoMap {
    TopoMap map;
    std::string map_id;
    std::vector<std::string> robot_labels; // one per node
};

// A robot the project watches (the Robots dock): where to reach it, what to call it. Tokens
// are not saved (a project file is shared; a token is a secret).
struct ProjectRobot {
    std::string name;
    std::string host;
    int port = 7600;
    bool tls = false;
    bool operator==(const ProjectRobot&) const = default;
};

// Everything a `.waymark` project file holds.
struct ProjectData {
    std::optional<RobotMap> robot;
    std::optional<UserMap> user;
    std::vector<CyclePair> loop_pairs; // picked in the studio, beside the crossing labels
    std::vector<Route> routes;
    int current_route = 0;
    ViewSettings view;
    std::optional<MarkerMap> marker_map;    // the markers modality's map (opened or learned)
    std::optional<ProjectTopoMap> topo_map; // the topological modality's map, with its names
    std::vector<ProjectRobot> robots;       // the robots of this building, in the Robots dock
};

inline constexpr int kProjectVersion = 1;

// Returns the project as JSON text of format waymark-project version 1; the maps and routes are
// embedded as the objects of docs/formats.md.
std::string projectToJsonText(const ProjectData& project);

// Parses project text; `source` names the file in messages. Checks that the user map belongs to
// the robot map and that routes and pairs name known lights. Throws InputError
// ("file: /robot_map/lights/3/x: expected a number, got string").
ProjectData parseProject(const std::string& text, const std::string& source);

} // namespace waymark::studio
