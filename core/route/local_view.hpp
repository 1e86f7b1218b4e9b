#pragma once

#include "route/instance_graph.hpp"
#include "route/route.hpp"

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// One robot-map record drawn in the local view.
struct LocalViewLight {
    size_t instance = 0;
    std::string instance_id, user_light;
    Pose2 pose;          // where it is drawn, user-map coordinates
    Pose2 robot_to_view; // maps this record's robot-map neighbourhood into the view
    double graph_distance = 0.0;
};

// The local view of paper §4.2 (Fig. 5): a window on the user map whose topology is the user
// map's but whose geometry is the robot map's, placed at the anchor light. Each user light in
// reach appears once, through the record reached first from the anchor's; across a jump the
// geometry is re-attached so the corridors join as they do in the building.
struct LocalView {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero(), half_size = Eigen::Vector2d::Zero();
    std::string anchor_light, anchor_instance;
    std::vector<LocalViewLight> lights;
    std::vector<std::vector<Eigen::Vector2d>> trajectory; // polylines, user-map coordinates

    // Returns the shown record nearest `point` within `maxDistance`, or nullptr.
    const LocalViewLight* nearest(const Eigen::Vector2d& point, double maxDistance) const;
};

// Returns the local view around `centre` (user-map coordinates) of the given half size. The
// anchor is the user light nearest the centre, seen through `anchorInstance` when that is one of
// its records, else through its first record. Returns an empty view for an empty map.
LocalView computeLocalView(const InstanceGraph& graph, const RobotMap& robot, const UserMap& user,
                           const Eigen::Vector2d& centre, const Eigen::Vector2d& halfSize,
                           const std::optional<std::string>& anchorInstance = std::nullopt);

// Returns the waypoint a click at `point` (user-map coordinates, inside the view) adds: anchored
// on the nearest record shown, with the click's offset from it in robot-map axes. Nothing when
// no light is shown within `maxDistance`.
std::optional<Waypoint> waypointAtClick(const LocalView& view, const Eigen::Vector2d& point,
                                        double maxDistance = 10.0);

// Returns where a waypoint is drawn in the view (user-map coordinates), or nothing when its
// record is not shown.
std::optional<Eigen::Vector2d> waypointInView(const LocalView& view, const InstanceGraph& graph,
                                              const Waypoint& waypoint);

} // namespace waymark
