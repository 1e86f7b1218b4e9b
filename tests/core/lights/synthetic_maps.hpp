// Synthetic robot maps for loop-closing, route and benchmark code: a corridor network with
// lights placed as in a world file (one per node, evenly spaced on the edges), driven along a
// walk with drifting odometry. Header-only; shared by tests/core and tests/bench.
#pragma once

#include "geometry/pose2.hpp"
#include "lights/robot_map.hpp"
#include "lights/user_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace waymark::synthetic {

// The true building: named nodes joined by straight corridors.
struct Corridors {
    std::vector<std::pair<std::string, Eigen::Vector2d>> nodes; // in declaration order
    std::vector<std::pair<std::string, std::string>> edges;
    double spacing = 5.0; // lights on an edge of length L: round(L / spacing) - 1 interior ones

    void node(const std::string& name, double x, double y) { nodes.push_back({name, {x, y}}); }
    void edge(const std::string& a, const std::string& b) { edges.push_back({a, b}); }
    Eigen::Vector2d at(const std::string& name) const {
        for (const auto& [n, p] : nodes)
            if (n == name)
                return p;
        throw std::invalid_argument("synthetic: unknown node " + name);
    }
};

// One physical light: id "N:<node>" or "E:<from>-<to>:<k>" as in the world format.
struct TrueLight {
    std::string id;
    Pose2 pose;
    std::optional<std::string> node;
};

// Returns the lights of the corridors: one at every node (along its first listed edge), and
// round(L / spacing) - 1 evenly spaced ones on every edge, oriented along it.
inline std::vector<TrueLight> placeLights(const Corridors& c) {
    std::vector<TrueLight> out;
    for (const auto& [name, p] : c.nodes) {
        double theta = 0;
        for (const auto& [a, b] : c.edges)
            if (a == name || b == name) {
                const Eigen::Vector2d d = c.at(b) - c.at(a);
                theta = std::atan2(d.y(), d.x());
                break;
            }
        out.push_back({"N:" + name, Pose2(p, wrapHalfTurn(theta)), name});
    }
    for (const auto& [a, b] : c.edges) {
        const Eigen::Vector2d pa = c.at(a), pb = c.at(b);
        const double l = (pb - pa).norm();
        const int m = static_cast<int>(std::round(l / c.spacing)) - 1;
        const double theta = std::atan2((pb - pa).y(), (pb - pa).x());
        for (int k = 1; k <= m; ++k)
            out.push_back({"E:" + a + "-" + b + ":" + std::to_string(k),
                           Pose2(pa + (pb - pa) * (double(k) / (m + 1)), wrapHalfTurn(theta)),
                           std::nullopt});
    }
    return out;
}

struct DriveParams {
    double step = 0.1;           // trajectory row spacing, metres
    double speed = 0.4;          // m/s, for the rows' time stamps
    double bias = 0.0;           // odometry heading drift, rad per metre
    double heading_noise = 0.0;  // heading random walk, rad per sqrt(metre)
    double distance_noise = 0.0; // relative distance error per row (standard deviation)
    unsigned seed = 1;
    double detect_radius = 1.0; // a light is recorded at the nearest row of each pass within this
    std::set<std::string> crossings; // nodes whose light records get the node name as crossing
};

// A robot map and the truth behind it.
struct Drive {
    RobotMap map;
    std::vector<Pose2> truth;      // true pose of every row
    std::vector<TrueLight> lights; // the building's lights
    double distance = 0.0;         // true distance driven
};

// Drives `walk` (node names; consecutive ones are joined by a straight line) with odometry that
// drifts as `params` says, and records every light at the nearest row of each pass under it.
// Record ids are "l1", "l2", ... in row order.
inline Drive drive(const Corridors& c, const std::vector<std::string>& walk,
                   const DriveParams& params = {}) {
    if (walk.size() < 2)
        throw std::invalid_argument("synthetic: a walk needs two nodes");
    Drive out;
    out.lights = placeLights(c);
    std::mt19937 rng(params.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);

    // Spatial hash of the lights.
    const double cell = 2 * params.detect_radius;
    auto key = [&](const Eigen::Vector2d& p) {
        const auto ix = static_cast<std::int64_t>(std::floor(p.x() / cell));
        const auto iy = static_cast<std::int64_t>(std::floor(p.y() / cell));
        return (ix << 32) ^ (iy & 0xffffffff);
    };
    std::unordered_map<std::int64_t, std::vector<size_t>> grid;
    for (size_t i = 0; i < out.lights.size(); ++i)
        grid[key(out.lights[i].pose.t)].push_back(i);

    struct Pass {
        bool open = false;
        size_t last = 0, best = 0;
        double bestD = 0;
    };
    std::vector<Pass> pass(out.lights.size());
    struct Record {
        size_t row, light;
    };
    std::vector<Record> records;
    std::vector<size_t> touched;

    Pose2 odo(c.at(walk[0]), 0.0);
    double error = 0.0; // odometry heading minus true heading
    auto addRow = [&](const Pose2& truth) {
        const size_t row = out.truth.size();
        out.truth.push_back(truth);
        out.map.trajectory.push_back(
            {row * params.step / params.speed, Pose2(odo.t, wrapAngle(truth.theta + error))});
        const auto ix = static_cast<std::int64_t>(std::floor(truth.t.x() / cell));
        const auto iy = static_cast<std::int64_t>(std::floor(truth.t.y() / cell));
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy) {
                const auto it = grid.find(((ix + dx) << 32) ^ ((iy + dy) & 0xffffffff));
                if (it == grid.end())
                    continue;
                for (size_t li : it->second) {
                    const double d = (out.lights[li].pose.t - truth.t).norm();
                    if (d > params.detect_radius)
                        continue;
                    Pass& p = pass[li];
                    if (p.open && p.last + 1 != row) {
                        records.push_back({p.best, li});
                        p.open = false;
                    }
                    if (!p.open) {
                        p = {true, row, row, d};
                        touched.push_back(li);
                    } else {
                        p.last = row;
                        if (d < p.bestD)
                            p.best = row, p.bestD = d;
                    }
                }
            }
    };
    const Eigen::Vector2d first = c.at(walk[1]) - c.at(walk[0]);
    addRow(Pose2(c.at(walk[0]), std::atan2(first.y(), first.x())));
    for (size_t k = 0; k + 1 < walk.size(); ++k) {
        const Eigen::Vector2d a = c.at(walk[k]), b = c.at(walk[k + 1]);
        const double heading = std::atan2((b - a).y(), (b - a).x());
        const int n = std::max(1, static_cast<int>(std::round((b - a).norm() / params.step)));
        const Eigen::Vector2d d = (b - a) / n;
        for (int i = 1; i <= n; ++i) {
            const double scale = 1.0 + params.distance_noise * gauss(rng);
            odo.t += Eigen::Rotation2Dd(error) * d * scale;
            error +=
                params.bias * d.norm() + params.heading_noise * std::sqrt(d.norm()) * gauss(rng);
            out.distance += d.norm();
            addRow(Pose2(a + d * i, heading));
        }
    }
    for (size_t li : touched)
        if (pass[li].open)
            records.push_back({pass[li].best, li}), pass[li].open = false;
    std::sort(records.begin(), records.end(), [](const Record& x, const Record& y) {
        return x.row != y.row ? x.row < y.row : x.light < y.light;
    });
    for (const auto& r : records) {
        const TrueLight& tl = out.lights[r.light];
        RobotMapLight l;
        l.id = "l" + std::to_string(out.map.lights.size() + 1);
        l.index = r.row;
        const Pose2 rel = out.truth[r.row].inverse() * tl.pose;
        const Pose2 recorded = out.map.trajectory[r.row].pose * rel;
        l.pose = Pose2(recorded.t, wrapHalfTurn(recorded.theta));
        l.truth = tl.id;
        if (tl.node && params.crossings.count(*tl.node))
            l.crossing = *tl.node;
        out.map.lights.push_back(l);
    }
    out.map.metres_per_pixel = 0.004;
    out.map.map_id = computeMapId(out.map);
    return out;
}

// Returns the ids of the records of physical light `truth`, in row order.
inline std::vector<std::string> recordsOf(const RobotMap& map, const std::string& truth) {
    std::vector<std::string> out;
    for (const auto& l : map.lights)
        if (l.truth == truth)
            out.push_back(l.id);
    return out;
}

// Returns the pose of robot-map record `i` after loop closing: the record kept relative to the
// corrected pose of the row it was seen from.
inline Pose2 correctedPose(const RobotMap& robot, const UserMap& user, size_t i) {
    const RobotMapLight& l = robot.lights[i];
    const Pose2 rel = robot.trajectory[l.index].pose.inverse() * l.pose;
    return user.trajectory[l.index].pose * rel;
}

inline size_t indexOfRecord(const RobotMap& map, const std::string& id) {
    for (size_t i = 0; i < map.lights.size(); ++i)
        if (map.lights[i].id == id)
            return i;
    throw std::invalid_argument("synthetic: no record " + id);
}

} // namespace waymark::synthetic
