#include "route/local_view.hpp"

#include <limits>
#include <queue>

namespace waymark {

const LocalViewLight* LocalView::nearest(const Eigen::Vector2d& point, double maxDistance) const {
    const LocalViewLight* best = nullptr;
    double bestD = maxDistance;
    for (const auto& l : lights) {
        const double d = (l.pose.t - point).norm();
        if (d <= bestD)
            bestD = d, best = &l;
    }
    return best;
}

LocalView computeLocalView(const InstanceGraph& graph, const RobotMap& robot, const UserMap& user,
                           const Eigen::Vector2d& centre, const Eigen::Vector2d& halfSize,
                           const std::optional<std::string>& anchorInstance) {
    LocalView view;
    view.centre = centre;
    view.half_size = halfSize;
    if (user.lights.empty() || graph.size() == 0)
        return view;
    const UserLight* anchor = &user.lights.front();
    for (const auto& l : user.lights)
        if ((l.pose.t - centre).norm() < (anchor->pose.t - centre).norm())
            anchor = &l;
    view.anchor_light = anchor->id;
    size_t start = graph.indexOf(anchor->instances.front());
    if (anchorInstance) {
        const size_t k = graph.indexOf(*anchorInstance);
        if (k != InstanceGraph::npos && graph.userLightOf(k) == anchor->id)
            start = k;
    }
    view.anchor_instance = graph.id(start);

    // Dijkstra from the anchor's record; a record keeps the transform of the way it was reached.
    const double reach = 1.5 * halfSize.norm() + (anchor->pose.t - centre).norm();
    const size_t n = graph.size();
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    std::vector<Pose2> toView(n);
    std::vector<char> done(n, 0);
    using Item = std::pair<double, size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    dist[start] = 0;
    toView[start] = graph.toUserMap(start);
    // Place the anchor record exactly on its user light.
    toView[start] =
        Pose2(anchor->pose.t - toView[start].rotation() * graph.pose(start).t, toView[start].theta);
    queue.push({0, start});
    std::vector<std::string> shownUser;
    while (!queue.empty()) {
        const auto [d, u] = queue.top();
        queue.pop();
        if (done[u] || d > reach)
            continue;
        done[u] = 1;
        const std::string& ul = graph.userLightOf(u);
        if (std::find(shownUser.begin(), shownUser.end(), ul) == shownUser.end()) {
            shownUser.push_back(ul);
            const Pose2 p = toView[u] * graph.pose(u);
            view.lights.push_back({u, graph.id(u), ul, p, toView[u], d});
        }
        for (const auto& e : graph.edges(u)) {
            const double nd = d + (e.jump ? 0.0 : e.length);
            if (nd >= dist[e.to])
                continue;
            dist[e.to] = nd;
            // Across a jump, the other record's neighbourhood is re-attached onto this one.
            toView[e.to] = e.jump ? toView[u] * graph.jumpTransform(e.to, u) : toView[u];
            queue.push({nd, e.to});
        }
    }

    // The trajectory between consecutive shown records of one chart.
    for (size_t u = 0; u < n; ++u) {
        if (!done[u])
            continue;
        for (const auto& e : graph.edges(u)) {
            if (e.jump || !done[e.to])
                continue;
            const size_t ra = robot.lights[u].index, rb = robot.lights[e.to].index;
            if (ra >= rb)
                continue; // each chain edge once, forwards
            std::vector<Eigen::Vector2d> line;
            for (size_t r = ra; r <= rb; ++r)
                line.push_back(toView[u] * robot.trajectory[r].pose.t);
            view.trajectory.push_back(std::move(line));
        }
    }
    return view;
}

std::optional<Waypoint> waypointAtClick(const LocalView& view, const Eigen::Vector2d& point,
                                        double maxDistance) {
    const LocalViewLight* l = view.nearest(point, maxDistance);
    if (!l)
        return std::nullopt;
    const Eigen::Vector2d inRobot = l->robot_to_view.inverse() * point;
    const Pose2 robotPose = l->robot_to_view.inverse() * l->pose;
    return Waypoint{l->user_light, l->instance_id, inRobot - robotPose.t};
}

std::optional<Eigen::Vector2d> waypointInView(const LocalView& view, const InstanceGraph& graph,
                                              const Waypoint& waypoint) {
    for (const auto& l : view.lights) {
        if (l.user_light != waypoint.light)
            continue;
        if (waypoint.instance && *waypoint.instance != l.instance_id) {
            // Same light through another record: place the offset through the jump.
            const size_t k = graph.indexOf(*waypoint.instance);
            if (k == InstanceGraph::npos)
                return std::nullopt;
            const Pose2 j = graph.jumpTransform(k, l.instance);
            return l.robot_to_view * (j * (graph.pose(k).t + waypoint.offset));
        }
        return l.robot_to_view * (graph.pose(l.instance).t + waypoint.offset);
    }
    return std::nullopt;
}

} // namespace waymark
