#include "markers/marker_explorer.hpp"

#include "markers/code_placement.hpp"
#include "markers/marker_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace waymark {
namespace {

double pathLength(const GlobalMap& g, const std::vector<std::string>& path) {
    double len = 0.0;
    for (size_t i = 1; i < path.size(); ++i)
        len += (g.observation_points.at(path[i]).t - g.observation_points.at(path[i - 1]).t).norm();
    return len;
}

} // namespace

std::optional<MarkerExploreGoal> nextExploreGoal(const MarkerMap& map, const std::string& at,
                                                 const ExploreTried& tried,
                                                 const MarkerExploreParams& params,
                                                 const SonarScans& scans) {
    size_t gi = 0;
    while (gi < map.global_maps.size() && !map.global_maps[gi].observation_points.count(at))
        ++gi;
    if (gi == map.global_maps.size())
        return std::nullopt;
    const GlobalMap& g = map.global_maps[gi];
    const auto nearestPoint = [&](const Eigen::Vector2d& p) {
        return closestObservationPoint(g, p).value_or("");
    };
    const auto clearOfPoints = [&](const Eigen::Vector2d& p) {
        for (const auto& [name, pose] : g.observation_points)
            if ((pose.t - p).norm() < params.min_gap_m)
                return false;
        return true;
    };
    std::optional<MarkerExploreGoal> best;
    for (const LocalMap& local : map.local_maps) {
        const auto o = g.observation_points.find(local.observation_point);
        if (o == g.observation_points.end())
            continue;
        const Eigen::Vector2d from = o->second.t;
        std::vector<std::string> way;
        for (const MappedCode& seen : local.codes) {
            if (tried.count({local.observation_point, seen.label}))
                continue;
            const auto c = g.codes.find(seen.label);
            if (c == g.codes.end())
                continue;
            const Eigen::Vector2d to = c->second.pose.t - from;
            const double d = to.norm();
            if (d - params.approach_m < params.min_gap_m)
                continue; // already close to it
            // Back from the approach spot toward O until O is its nearest point.
            const Eigen::Vector2d u = to / d;
            double reach = d - params.approach_m;
            while (reach >= params.min_gap_m &&
                   nearestPoint(from + reach * u) != local.observation_point)
                reach -= 0.1;
            if (reach < params.min_gap_m)
                continue;
            const Eigen::Vector2d spot = from + reach * u;
            if (!clearOfPoints(spot))
                continue;
            if (way.empty())
                way = shortestObservationPath(g, at, local.observation_point);
            if (way.empty())
                break; // O is not reachable over the passages
            const double len = pathLength(g, way) + reach;
            if (!best || len < best->path_m)
                best = MarkerExploreGoal{gi, local.observation_point, seen.label, spot, len, false};
        }
    }
    if (best)
        return best;
    // In front of the codes: lines nobody has looked along, for the sonars to check.
    for (const auto& [label, code] : g.codes) {
        const Eigen::Vector2d n(std::cos(code.pose.theta), std::sin(code.pose.theta));
        Eigen::Vector2d spot = code.pose.t + params.approach_m * n;
        const std::string from = nearestPoint(spot);
        if (from.empty() || tried.count({from, label + "/front"}))
            continue;
        const Eigen::Vector2d o = g.observation_points.at(from).t;
        if ((spot - o).norm() > params.max_unseen_line_m)
            spot = o + (spot - o) * (params.max_unseen_line_m / (spot - o).norm());
        if (nearestPoint(spot) != from || !clearOfPoints(spot))
            continue;
        const auto way = shortestObservationPath(g, at, from);
        if (way.empty())
            continue;
        const double len = pathLength(g, way) + (spot - o).norm();
        if (!best || len < best->path_m)
            best = MarkerExploreGoal{gi, from, label + "/front", spot, len, true};
    }
    if (best)
        return best;
    // Round corners: a step from a point to where some mapped code should be readable.
    // The robot knows no wall: readable as far as range and angle tell (code_placement's rule).
    CodeVisibility vis;
    vis.range_m = params.view_distance_m;
    vis.min_range_m = 0.0;
    vis.max_angle = params.view_angle;
    const auto readable = [&](const Eigen::Vector2d& p) {
        for (const auto& [label, code] : g.codes)
            if (codeReadable({}, p, PlacedCode{code.pose.t, code.pose.theta}, vis))
                return true;
        return false;
    };
    for (const auto& [name, pose] : g.observation_points) {
        std::vector<std::string> way;
        for (int k = 0; k < 8; ++k) {
            const std::string key = "step/" + std::to_string(k);
            if (tried.count({name, key}))
                continue;
            const double a = k * kPi / 4;
            const Eigen::Vector2d spot =
                pose.t + params.step_m * Eigen::Vector2d(std::cos(a), std::sin(a));
            if (nearestPoint(spot) != name || !clearOfPoints(spot) || !readable(spot))
                continue;
            if (way.empty())
                way = shortestObservationPath(g, at, name);
            if (way.empty())
                break;
            const double len = pathLength(g, way) + params.step_m;
            if (!best || len < best->path_m)
                best = MarkerExploreGoal{gi, name, key, spot, len, true};
        }
    }
    if (best)
        return best;
    // Last, into the openings the sonars found: the way through a door no code is seen through.
    for (const auto& [name, scan] : scans) {
        const auto o = g.observation_points.find(name);
        if (o == g.observation_points.end())
            continue;
        std::vector<std::string> way;
        const size_t n = scan.ranges.size();
        for (size_t j = 0; j < n; ++j) {
            const std::string key = "open/" + std::to_string(j);
            const double r = scan.ranges[j];
            // Farther than both neighbours: the sonars' cone (+-20 degrees) fills a door seen
            // from a metre away, so a door shows as the wall being farther there.
            const double left = scan.ranges[(j + n - 1) % n], right = scan.ranges[(j + 1) % n];
            const bool farther =
                r >= left && r >= right && r >= std::min(left, right) + params.open_bump_m;
            if ((r < params.open_range_m && !farther) || tried.count({name, key}))
                continue;
            const double a = o->second.theta + 2.0 * kPi * double(j) / double(n);
            const double s = std::min(r - params.open_margin_m, params.open_step_m);
            const Eigen::Vector2d spot =
                o->second.t + s * Eigen::Vector2d(std::cos(a), std::sin(a));
            if (!clearOfPoints(spot))
                continue;
            if (way.empty())
                way = shortestObservationPath(g, at, name);
            if (way.empty())
                break;
            const double len = pathLength(g, way) + s;
            if (!best || len < best->path_m)
                best = MarkerExploreGoal{gi, name, key, spot, len, true};
        }
    }
    return best;
}

} // namespace waymark
