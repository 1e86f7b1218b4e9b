#include "route/route_conversion.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace waymark {
namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, double>>;

// The instance graph as a Boost graph with one extra source vertex (index n) joined to the
// allowed start records.
struct Search {
    std::vector<size_t> pred;
    std::vector<double> dist;
};

Search shortestFrom(const InstanceGraph& g, const std::vector<size_t>& sources) {
    const size_t n = g.size();
    Graph bg(n + 1);
    for (size_t u = 0; u < n; ++u)
        for (const auto& e : g.edges(u))
            boost::add_edge(u, e.to, e.length, bg);
    for (size_t s : sources)
        boost::add_edge(n, s, 0.0, bg);
    Search out{std::vector<size_t>(n + 1), std::vector<double>(n + 1)};
    boost::dijkstra_shortest_paths(
        bg, n, boost::predecessor_map(out.pred.data()).distance_map(out.dist.data()));
    return out;
}

bool isJump(const InstanceGraph& g, size_t a, size_t b) {
    bool chain = false, jump = false;
    for (const auto& e : g.edges(a))
        if (e.to == b)
            (e.jump ? jump : chain) = true;
    return jump && !chain;
}

} // namespace

RouteError::RouteError(int waypoint, const std::string& problem)
    : std::runtime_error(waypoint > 0 ? "waypoint " + std::to_string(waypoint) + ": " + problem
                                      : problem),
      waypoint_(waypoint) {}

Mission convertRoute(const Route& route, const RobotMap& robot, const UserMap& user,
                     const ConversionParams& params) {
    if (route.waypoints.size() < 2)
        throw RouteError(0, "route \"" + route.name + "\" needs at least two waypoints, has " +
                                std::to_string(route.waypoints.size()));
    std::unique_ptr<InstanceGraph> graphPtr;
    try {
        graphPtr = std::make_unique<InstanceGraph>(robot, user, params.jump_cost);
    } catch (const std::invalid_argument& e) {
        throw RouteError(0, e.what());
    }
    const InstanceGraph& g = *graphPtr;

    // The records each waypoint may use.
    std::vector<std::vector<size_t>> allowed;
    for (size_t i = 0; i < route.waypoints.size(); ++i) {
        const Waypoint& w = route.waypoints[i];
        const int number = static_cast<int>(i + 1);
        if (!user.findLight(w.light))
            throw RouteError(number, "unknown user-map light \"" + w.light + "\"");
        if (w.instance) {
            const size_t k = g.indexOf(*w.instance);
            if (k == InstanceGraph::npos)
                throw RouteError(number, "unknown robot-map light \"" + *w.instance + "\"");
            if (g.userLightOf(k) != w.light)
                throw RouteError(number, "robot-map light \"" + *w.instance +
                                             "\" is not an instance of \"" + w.light + "\"");
            allowed.push_back({k});
        } else {
            allowed.push_back(g.instancesOf(w.light));
        }
    }

    Mission mission;
    mission.map_id = robot.map_id;
    mission.name = route.name;

    // A run of points in one chart: where the robot is, then the lights its path passes. It is
    // flushed into segments at a jump and at each waypoint: the polyline is simplified so that
    // no passed light lies further than `chain_tolerance` from its segment. The learned path
    // bends with the odometry drift; straight segments across it would leave the lights (and
    // the corridor) behind.
    struct RunPoint {
        Eigen::Vector2d p;
        std::string light; // empty for a waypoint that is no light
    };
    std::vector<RunPoint> run;
    auto flush = [&](std::optional<int> waypoint) {
        if (run.size() < 2)
            return;
        std::vector<char> keep(run.size(), 0);
        keep.front() = keep.back() = 1;
        std::vector<std::pair<size_t, size_t>> stack{{0, run.size() - 1}};
        while (!stack.empty()) {
            const auto [a, b] = stack.back();
            stack.pop_back();
            const Eigen::Vector2d d = run[b].p - run[a].p;
            double worst = -1;
            size_t at = a;
            for (size_t k = a + 1; k < b; ++k) {
                const Eigen::Vector2d r = run[k].p - run[a].p;
                const double dist =
                    d.norm() > 1e-9 ? std::abs(d.x() * r.y() - d.y() * r.x()) / d.norm() : r.norm();
                if (dist > worst)
                    worst = dist, at = k;
            }
            if (worst > params.chain_tolerance) {
                keep[at] = 1;
                stack.push_back({a, at});
                stack.push_back({at, b});
            }
        }
        size_t from = 0;
        for (size_t k = 1; k < run.size(); ++k) {
            if (!keep[k])
                continue;
            SegmentStep seg{run[from].p, run[k].p, std::nullopt, {}};
            for (size_t j = from; j <= k; ++j)
                if (!run[j].light.empty())
                    seg.lights.push_back(run[j].light);
            if (k + 1 == run.size())
                seg.waypoint = waypoint;
            if ((seg.to - seg.from).norm() > 1e-6)
                mission.steps.push_back(std::move(seg));
            else if (waypoint && k + 1 == run.size() && !mission.steps.empty())
                if (auto* last = std::get_if<SegmentStep>(&mission.steps.back()))
                    last->waypoint = waypoint;
            from = k;
        }
        run = {run.back()};
    };

    size_t at = InstanceGraph::npos;
    for (size_t i = 0; i + 1 < route.waypoints.size(); ++i) {
        const std::vector<size_t> sources =
            at == InstanceGraph::npos ? allowed[i] : std::vector<size_t>{at};
        const Search s = shortestFrom(g, sources);
        size_t target = InstanceGraph::npos;
        double best = std::numeric_limits<double>::infinity();
        for (size_t t : allowed[i + 1])
            if (s.dist[t] < best)
                best = s.dist[t], target = t;
        // Boost marks unreachable records with the largest double, not infinity.
        if (target == InstanceGraph::npos || !(best < std::numeric_limits<double>::max() / 2))
            throw RouteError(static_cast<int>(i + 2),
                             "no mapped corridor joins light \"" + route.waypoints[i].light +
                                 "\" (waypoint " + std::to_string(i + 1) + ") and light \"" +
                                 route.waypoints[i + 1].light + "\"");
        std::vector<size_t> path;
        for (size_t v = target; v != g.size(); v = s.pred[v])
            path.push_back(v);
        std::reverse(path.begin(), path.end());

        if (at == InstanceGraph::npos) {
            at = path.front();
            run = {{g.pose(at).t + route.waypoints[i].offset, ""}};
        }
        // The light the leg starts from is a landmark of its first segment.
        if (run.size() == 1 && run.front().light.empty())
            run.front().light = g.id(at);
        for (size_t k = 1; k < path.size(); ++k) {
            const size_t a = path[k - 1], b = path[k];
            if (isJump(g, a, b)) {
                // Drive to the light itself (unless standing at the waypoint on it), re-attach.
                if (k > 1)
                    run.push_back({g.pose(a).t, g.id(a)});
                flush(std::nullopt);
                mission.steps.push_back(JumpStep{g.id(a), g.id(b), g.jumpRotation(a, b)});
                run = {{g.jumpTransform(a, b) * run.back().p, g.id(b)}};
            } else {
                run.push_back({g.pose(b).t, g.id(b)});
            }
            at = b;
        }
        const Eigen::Vector2d end = g.pose(target).t + route.waypoints[i + 1].offset;
        if (route.waypoints[i + 1].offset.norm() > 1e-9) {
            run.push_back({end, ""});
        } else if (run.size() == 1) {
            run.push_back({end, g.id(target)}); // same light twice: nothing to drive
        }
        flush(static_cast<int>(i + 1));
    }
    if (mission.counts().first == 0)
        throw RouteError(0,
                         "route \"" + route.name + "\" does not move: all its waypoints coincide");
    return mission;
}

} // namespace waymark
