#include "markers/marker_path.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace waymark {
namespace {

using Graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                          boost::property<boost::edge_weight_t, double>>;

// Signed angle from direction u to direction v, in [-pi, pi); 0 when either is null.
double angleBetween(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    if (u.squaredNorm() == 0 || v.squaredNorm() == 0)
        return 0.0;
    return angleDiff(std::atan2(v.y(), v.x()), std::atan2(u.y(), u.x()));
}

} // namespace

std::optional<std::string> closestObservationPoint(const GlobalMap& map,
                                                   const Eigen::Vector2d& position) {
    std::optional<std::string> best;
    double best_d = std::numeric_limits<double>::infinity();
    for (const auto& [name, pose] : map.observation_points) {
        const double d = (pose.t - position).norm();
        if (d < best_d) {
            best_d = d;
            best = name;
        }
    }
    return best;
}

std::vector<std::string> shortestObservationPath(const GlobalMap& map, const std::string& from,
                                                 const std::string& to) {
    if (!map.observation_points.count(from) || !map.observation_points.count(to))
        return {};
    if (from == to)
        return {from};
    std::vector<std::string> names;
    std::map<std::string, size_t> index;
    for (const auto& [name, pose] : map.observation_points) {
        index[name] = names.size();
        names.push_back(name);
    }
    Graph g(names.size());
    for (const auto& [a, b] : map.passages.empty() ? map.links : map.passages) {
        if (!index.count(a) || !index.count(b) || a == b)
            continue;
        const double len = (map.observation_points.at(a).t - map.observation_points.at(b).t).norm();
        boost::add_edge(index[a], index[b], len, g);
    }
    std::vector<Graph::vertex_descriptor> pred(names.size());
    std::vector<double> dist(names.size());
    const Graph::vertex_descriptor src = index[from];
    boost::dijkstra_shortest_paths(g, src,
                                   boost::predecessor_map(pred.data()).distance_map(dist.data()));
    Graph::vertex_descriptor v = index[to];
    if (pred[v] == v)
        return {};
    std::vector<std::string> path;
    for (; v != src; v = pred[v])
        path.push_back(names[v]);
    path.push_back(from);
    std::reverse(path.begin(), path.end());
    return path;
}

bool causesTurnaround(const Pose2& robot, const Eigen::Vector2d& p_i,
                      const Eigen::Vector2d& p_next) {
    const Eigen::Vector2d r_vect(std::cos(robot.theta), std::sin(robot.theta));
    const double a1 = angleBetween(r_vect, p_i - robot.t);
    const double a2 = angleBetween(p_i - robot.t, p_next - p_i);
    const double b3 = angleBetween(r_vect, p_next - robot.t);
    return std::abs(a1) + std::abs(a2) > std::abs(b3) + kPi / 2;
}

std::optional<MarkerPlan> planMarkerPath(const GlobalMap& map, const Pose2& robot,
                                         const Eigen::Vector2d& destination, double reached_m,
                                         double first_slack_m) {
    const auto nearest = closestObservationPoint(map, robot.t);
    const auto last = closestObservationPoint(map, destination);
    if (!nearest || !last)
        return std::nullopt;
    MarkerPlan plan;
    // p_1: of the points at most first_slack_m farther than the nearest, the one with the
    // shortest way on. Walked passages zigzag as the exploration did, and the nearest point's
    // way can first walk back past the next one; chosen afresh at every fix, the nearest
    // alternates between the two and the robot walks to and fro.
    const double near = (map.observation_points.at(*nearest).t - robot.t).norm();
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [name, pose] : map.observation_points) {
        const double d = (pose.t - robot.t).norm();
        if (name != *nearest && d > near + first_slack_m)
            continue;
        std::vector<std::string> path = shortestObservationPath(map, name, *last);
        if (path.empty())
            continue;
        double len = d;
        for (size_t k = 1; k < path.size(); ++k)
            len += (map.observation_points.at(path[k]).t - map.observation_points.at(path[k - 1]).t)
                       .norm();
        // Ties (and the paper's rule, slack 0) keep the nearest point.
        if (len < best - 1e-9 || (name == *nearest && len <= best + 1e-9)) {
            best = len;
            plan.path = std::move(path);
        }
    }
    if (plan.path.empty())
        return std::nullopt;
    // The sequence to follow: the waypoints, then the destination (index == path.size()).
    const auto at = [&](size_t i) -> Eigen::Vector2d {
        return i < plan.path.size() ? map.observation_points.at(plan.path[i]).t : destination;
    };
    size_t i = 0;
    while (i < plan.path.size() && (at(i) - robot.t).norm() <= reached_m)
        ++i;
    // Over walked passages every waypoint is kept: skipping one cuts a corner the robot never
    // walked (through a door jamb).
    if (map.passages.empty() && i < plan.path.size() && causesTurnaround(robot, at(i), at(i + 1))) {
        ++i;
        plan.turnaround_skip = true;
    }
    plan.target = at(i);
    if (i < plan.path.size())
        plan.target_point = plan.path[i];
    return plan;
}

} // namespace waymark
