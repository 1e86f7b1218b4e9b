#pragma once

#include "route/instance_graph.hpp"
#include "route/route.hpp"
#include "vda5050/vda_order.hpp"

#include <vector>

namespace waymark::vda {

struct OrderRouteParams {
    double max_node_distance_m = 5.0; // a node farther than this from every light is unreachable
    double start_tolerance_m = 1.0;   // a first node without allowedDeviationXy: how near to stand
};

// Returns the route from the robot's pose (robot-map frame) through `nodes` (user-map frame):
// the first waypoint is where the robot stands, on its nearest record; each node becomes a
// waypoint on the nearest user light, through the record of that light nearest the waypoint
// before it, with the node's offset carried into that record's robot-map axes (the inverse of
// the record's correction). Throws VdaRejection "noRouteError" naming the node: on another map
// than `user`, or farther than `max_node_distance_m` from every light.
Route routeForNodes(const std::vector<OrderNode>& nodes, const Pose2& robotPose,
                    const InstanceGraph& graph, const UserMap& user, const std::string& name,
                    const OrderRouteParams& params = {});

// Returns the mission that drives routeForNodes(): converted with jumps (convertRoute). Throws
// VdaRejection "noRouteError" when the conversion finds no way (RouteError), naming the node.
Mission missionForNodes(const std::vector<OrderNode>& nodes, const Pose2& robotPose,
                        const RobotMap& robot, const UserMap& user, const InstanceGraph& graph,
                        const std::string& name, const OrderRouteParams& params = {});

// Throws VdaRejection "noRouteError" unless the robot (user-map position `robotOnUser`) stands
// within the first node's allowedDeviationXy (or `start_tolerance_m`): a new order's first node
// must be trivially reachable (§6.6.1).
void checkFirstNodeReachable(const OrderNode& first, const Eigen::Vector2d& robotOnUser,
                             const std::string& orderId, const OrderRouteParams& params = {});

} // namespace waymark::vda
