// Landmark coverage of a mission's segments (ceiling-lights-user-map.txt §6).
#include "route/route_health.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace waymark {
namespace {

// Written numbers are rounded like the mission's own (docs/formats.md).
double q(double v) {
    return std::round(v * 1e6) / 1e6;
}

// Slack for a light exactly at a segment end: missions are written rounded to 1e-6 m.
constexpr double kEndSlack = 1e-6;

// `carried`: metres driven without a light before this segment's start (a route that goes on
// past a waypoint is one stretch); `trailing` receives the blind metres at its end.
SegmentHealth checkSegment(const SegmentStep& seg, const RobotMap& robot,
                           const RouteHealthParams& params, double carried, double& trailing) {
    SegmentHealth h;
    const Eigen::Vector2d d = seg.to - seg.from;
    h.length = d.norm();
    std::vector<const RobotMapLight*> candidates;
    if (!seg.lights.empty()) {
        for (const auto& id : seg.lights)
            if (const RobotMapLight* l = robot.findLight(id))
                candidates.push_back(l);
    } else {
        for (const auto& l : robot.lights)
            candidates.push_back(&l);
    }
    std::vector<double> along;
    for (const RobotMapLight* l : candidates) {
        const Eigen::Vector2d rel = l->pose.t - seg.from;
        const double a = h.length > 0 ? rel.dot(d) / h.length : 0.0;
        const double lateral =
            h.length > 0 ? std::abs(d.x() * rel.y() - d.y() * rel.x()) / h.length : rel.norm();
        if (lateral <= params.corridor && a >= -kEndSlack && a <= h.length + kEndSlack)
            along.push_back(std::clamp(a, 0.0, h.length));
    }
    std::sort(along.begin(), along.end());
    h.lights_passed = static_cast<int>(along.size());
    double previous = -carried; // the last light, along this segment (before its start)
    for (const double a : along) {
        h.longest_gap = std::max(h.longest_gap, a - previous);
        previous = a;
    }
    h.longest_gap = std::max(h.longest_gap, h.length - previous);
    trailing = h.length - previous;
    h.warning = h.longest_gap > params.gap_limit;
    return h;
}

} // namespace

int RouteHealth::warnings() const {
    return static_cast<int>(std::count_if(segments.begin(), segments.end(),
                                          [](const SegmentHealth& s) { return s.warning; }));
}

RouteHealth checkRouteHealth(const Mission& mission, const RobotMap& robot,
                             const RouteHealthParams& params) {
    if (!std::isfinite(params.corridor) || params.corridor < 0)
        throw std::invalid_argument("route health: corridor must be >= 0 m, got " +
                                    std::to_string(params.corridor));
    if (!std::isfinite(params.gap_limit) || params.gap_limit <= 0)
        throw std::invalid_argument("route health: gap limit must be > 0 m, got " +
                                    std::to_string(params.gap_limit));
    RouteHealth health;
    health.gap_limit = params.gap_limit;
    health.corridor = params.corridor;
    double carried = 0.0;              // blind metres at the end of the previous segment
    const SegmentStep* last = nullptr; // the previous segment, when no jump came after it
    for (size_t i = 0; i < mission.steps.size(); ++i) {
        const auto* seg = std::get_if<SegmentStep>(&mission.steps[i]);
        if (!seg) {
            last = nullptr; // a jump is made at a light: the robot has just seen one
            continue;
        }
        // A segment that starts where the previous one ended continues its blind stretch.
        if (!last || (last->to - seg->from).norm() > 1e-3)
            carried = 0.0;
        double trailing = 0.0;
        SegmentHealth h = checkSegment(*seg, robot, params, carried, trailing);
        carried = trailing;
        last = seg;
        h.segment = health.segments.size();
        h.step = i;
        health.max_gap = std::max(health.max_gap, h.longest_gap);
        health.segments.push_back(h);
    }
    return health;
}

nlohmann::ordered_json routeHealthToJson(const RouteHealth& health) {
    nlohmann::ordered_json segments = nlohmann::ordered_json::array();
    for (const auto& s : health.segments)
        segments.push_back({{"segment", s.segment},
                            {"step", s.step},
                            {"length_m", q(s.length)},
                            {"lights_passed", s.lights_passed},
                            {"longest_gap_m", q(s.longest_gap)},
                            {"warning", s.warning}});
    nlohmann::ordered_json j;
    j["health"] = std::move(segments);
    j["max_gap_m"] = q(health.max_gap);
    j["limit_m"] = q(health.gap_limit);
    j["corridor_m"] = q(health.corridor);
    j["warnings"] = health.warnings();
    return j;
}

} // namespace waymark
