#include "vda5050/order_route.hpp"

#include "route/route_conversion.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace waymark::vda {
namespace {

[[noreturn]] void noRoute(const OrderNode& n, const std::string& why) {
    throw VdaRejection(VdaError{"noRouteError", why, {{"nodeId", n.id}}, false});
}

std::string metres(double v) {
    std::ostringstream s;
    s.precision(2);
    s << std::fixed << v << " m";
    return s.str();
}

} // namespace

Route routeForNodes(const std::vector<OrderNode>& nodes, const Pose2& robotPose,
                    const InstanceGraph& graph, const UserMap& user, const std::string& name,
                    const OrderRouteParams& params) {
    Route route;
    route.name = name;
    const size_t here = nearestInstance(graph, robotPose.t);
    if (here == InstanceGraph::npos)
        throw VdaRejection(VdaError{"noRouteError", "the robot's map holds no light", {}, false});
    route.waypoints.push_back(
        Waypoint{graph.userLightOf(here), graph.id(here), robotPose.t - graph.pose(here).t});
    Eigen::Vector2d previous = robotPose.t; // robot-map point of the waypoint before
    for (const OrderNode& n : nodes) {
        if (!n.position)
            noRoute(n, "node " + n.id + " has no nodePosition");
        if (n.position->map_id != user.robot_map_id)
            noRoute(n, "node " + n.id + " lies on map " + n.position->map_id +
                           ", the robot holds map " + user.robot_map_id);
        const Eigen::Vector2d q = n.position->xy;
        const UserLight* nearest = nullptr;
        double best = std::numeric_limits<double>::infinity();
        for (const auto& l : user.lights)
            if (const double d = (l.pose.t - q).norm();
                d < best && !graph.instancesOf(l.id).empty())
                best = d, nearest = &l;
        if (!nearest || best > params.max_node_distance_m)
            noRoute(n, "node " + n.id + " is " + (nearest ? metres(best) : std::string("far")) +
                           " from the nearest light of the map, more than " +
                           metres(params.max_node_distance_m));
        // Of the light's records, the one nearest the waypoint before: no needless jump.
        size_t pick = InstanceGraph::npos;
        double pickD = std::numeric_limits<double>::infinity();
        for (size_t k : graph.instancesOf(nearest->id))
            if (const double d = (graph.pose(k).t - previous).norm(); d < pickD)
                pickD = d, pick = k;
        const Eigen::Vector2d inRobot = graph.toUserMap(pick).inverse() * q;
        route.waypoints.push_back(
            Waypoint{nearest->id, graph.id(pick), inRobot - graph.pose(pick).t});
        previous = inRobot;
    }
    return route;
}

Mission missionForNodes(const std::vector<OrderNode>& nodes, const Pose2& robotPose,
                        const RobotMap& robot, const UserMap& user, const InstanceGraph& graph,
                        const std::string& name, const OrderRouteParams& params) {
    const Route route = routeForNodes(nodes, robotPose, graph, user, name, params);
    try {
        return convertRoute(route, robot, user);
    } catch (const RouteError& e) {
        // Waypoint 1 is where the robot stands, node i is waypoint i + 2 (1-based).
        const int i = std::max(0, e.waypoint() - 2);
        noRoute(nodes[std::min<size_t>(size_t(i), nodes.size() - 1)],
                std::string("no way to drive the order: ") + e.what());
    }
}

void checkFirstNodeReachable(const OrderNode& first, const Eigen::Vector2d& robotOnUser,
                             const std::string& orderId, const OrderRouteParams& params) {
    if (!first.position)
        return;
    // 0 would ask the impossible of a robot that localizes on lights: the vehicle decides.
    double tolerance = first.position->allowed_deviation_xy.value_or(0.0);
    if (tolerance <= 0.0)
        tolerance = params.start_tolerance_m;
    const double d = (first.position->xy - robotOnUser).norm();
    if (d > tolerance)
        throw VdaRejection(VdaError{"noRouteError",
                                    "the first node " + first.id +
                                        " is not trivially reachable: "
                                        "the robot stands " +
                                        metres(d) + " from it, more than " + metres(tolerance),
                                    {{"orderId", orderId}, {"nodeId", first.id}},
                                    false});
}

} // namespace waymark::vda
