#include "route/instance_graph.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

namespace waymark {

InstanceGraph::InstanceGraph(const RobotMap& robot, const UserMap& user, double jumpCost)
    : robot_(robot), user_(user), adjacency_(robot.lights.size()), userOf_(robot.lights.size()) {
    if (user.robot_map_id != robot.map_id)
        throw std::invalid_argument("the user map was made from another robot map (" +
                                    user.robot_map_id.substr(0, 12) + "…, this one is " +
                                    robot.map_id.substr(0, 12) + "…)");
    if (user.trajectory.size() != robot.trajectory.size())
        throw std::invalid_argument("the user map's trajectory does not match the robot map's");
    std::map<std::string, size_t> index;
    for (size_t i = 0; i < robot.lights.size(); ++i)
        index[robot.lights[i].id] = i;
    std::map<std::string, std::vector<size_t>> members;
    for (const auto& ul : user.lights)
        for (const auto& inst : ul.instances) {
            const auto it = index.find(inst);
            if (it == index.end())
                throw std::invalid_argument("user light " + ul.id + " names unknown record " +
                                            inst);
            userOf_[it->second] = ul.id;
            members[ul.id].push_back(it->second);
        }
    for (size_t i = 0; i < userOf_.size(); ++i)
        if (userOf_[i].empty())
            throw std::invalid_argument("robot-map light " + robot.lights[i].id +
                                        " belongs to no user light");

    std::vector<size_t> order(robot.lights.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return robot.lights[a].index < robot.lights[b].index;
    });
    for (size_t k = 1; k < order.size(); ++k) {
        const size_t a = order[k - 1], b = order[k];
        const double len = (robot.lights[a].pose.t - robot.lights[b].pose.t).norm();
        adjacency_[a].push_back({b, false, len});
        adjacency_[b].push_back({a, false, len});
    }
    for (const auto& [light, list] : members)
        for (size_t x : list)
            for (size_t y : list)
                if (x != y)
                    adjacency_[x].push_back({y, true, jumpCost});
}

size_t InstanceGraph::indexOf(const std::string& id) const {
    for (size_t i = 0; i < robot_.lights.size(); ++i)
        if (robot_.lights[i].id == id)
            return i;
    return npos;
}

std::vector<size_t> InstanceGraph::instancesOf(const std::string& userLight) const {
    std::vector<size_t> out;
    for (size_t i = 0; i < userOf_.size(); ++i)
        if (userOf_[i] == userLight)
            out.push_back(i);
    return out;
}

Pose2 InstanceGraph::toUserMap(size_t instance) const {
    const size_t row = robot_.lights[instance].index;
    return user_.trajectory[row].pose * robot_.trajectory[row].pose.inverse();
}

double InstanceGraph::jumpRotation(size_t from, size_t to) const {
    // The user map knows the phase only as well as its loop closing spread the heading error;
    // the two records' tube orientations know it exactly, modulo pi. The user map picks the
    // half turn, the records give the angle.
    const double approx = wrapAngle(toUserMap(from).theta - toUserMap(to).theta);
    return wrapAngle(resolveHalfTurn(pose(to).theta - pose(from).theta, approx));
}

Pose2 InstanceGraph::jumpTransform(size_t from, size_t to) const {
    const double r = jumpRotation(from, to);
    const Eigen::Vector2d t = pose(to).t - Eigen::Rotation2Dd(r) * pose(from).t;
    return {t, r};
}

size_t nearestInstance(const InstanceGraph& graph, const Eigen::Vector2d& point) {
    size_t best = InstanceGraph::npos;
    double bestD = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < graph.size(); ++k) {
        const double d = (graph.pose(k).t - point).squaredNorm();
        if (d < bestD)
            bestD = d, best = k;
    }
    return best;
}

std::optional<Pose2> robotPoseOnUserMap(const InstanceGraph& graph, const Pose2& pose) {
    const size_t k = nearestInstance(graph, pose.t);
    if (k == InstanceGraph::npos)
        return std::nullopt;
    return graph.toUserMap(k) * pose;
}

} // namespace waymark
