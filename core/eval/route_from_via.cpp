#include "eval/route_from_via.hpp"

#include <limits>
#include <stdexcept>

namespace waymark {

Eigen::Vector2d viaPoint(const ViaItem& item, const World& world) {
    const Eigen::Vector2d a = world.nodes.at(item.node);
    if (!item.isPoint())
        return a;
    const Eigen::Vector2d b = world.nodes.at(*item.toward);
    return a + item.distance * (b - a).normalized();
}

Route routeFromVia(const ScenarioRoute& route, const World& world, const RobotMap& robot,
                   const UserMap& user, const std::vector<Pose2>& truthRows) {
    Route out;
    out.name = route.name;
    for (const auto& item : route.via) {
        const Eigen::Vector2d p = viaPoint(item, world);
        // The mapped world light nearest the point.
        const UserLight* best = nullptr;
        const WorldLight* bestWorld = nullptr;
        double bestD = std::numeric_limits<double>::infinity();
        for (const auto& ul : user.lights) {
            if (!ul.truth)
                continue;
            const WorldLight* w = world.findLight(*ul.truth);
            if (!w)
                continue;
            const double d = (Eigen::Vector2d(w->x, w->y) - p).norm();
            if (d < bestD)
                bestD = d, best = &ul, bestWorld = w;
        }
        if (!best || (!item.isPoint() && bestD > 1.0))
            throw std::runtime_error("route \"" + route.name + "\": no mapped light near node " +
                                     item.node);
        Waypoint w;
        w.light = best->id;
        if (item.isPoint()) {
            // Express the world offset in the chart of one record: rotate by that row's heading
            // error (true heading to odometry heading).
            const RobotMapLight* inst = robot.findLight(best->instances.front());
            // Without true poses (a remote robot), the record's orientation against its world
            // light's gives the chart's rotation, modulo pi: drift stays well below pi/2.
            const double err = truthRows.empty() ? halfTurnDiff(inst->pose.theta, bestWorld->theta)
                                                 : robot.trajectory[inst->index].pose.theta -
                                                       truthRows.at(inst->index).theta;
            w.instance = inst->id;
            w.offset = Eigen::Rotation2Dd(err) * (p - Eigen::Vector2d(bestWorld->x, bestWorld->y));
        }
        out.waypoints.push_back(w);
    }
    return out;
}

} // namespace waymark
