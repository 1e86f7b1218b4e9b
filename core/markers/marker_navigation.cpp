#include "markers/marker_navigation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace waymark {
namespace {

double yawLimit(const MarkerNavParams& p) {
    return p.head_yaw_limit ? std::min(*p.head_yaw_limit, p.head_yaw_range) : p.head_yaw_range;
}

} // namespace

std::vector<double> sweepYaws(const MarkerNavParams& params) {
    const double limit = yawLimit(params);
    std::vector<double> yaws;
    if (!params.sweep_yaws.empty()) {
        for (double y : params.sweep_yaws)
            yaws.push_back(std::clamp(y, -limit, limit));
        return yaws;
    }
    // Straight ahead first (the likeliest place after a move), then alternately left and right.
    yaws.push_back(0.0);
    const double step = 0.7;
    for (double a = step; a < limit + step; a += step) {
        const double y = std::min(a, limit);
        yaws.push_back(y);
        yaws.push_back(-y);
        if (y >= limit)
            break;
    }
    return yaws;
}

std::optional<CodeToLookAt> bestCodeToLookAt(const GlobalMap& map, const Pose2& pose,
                                             const MarkerNavParams& params) {
    const double limit = yawLimit(params);
    std::optional<CodeToLookAt> best;
    for (const auto& [label, code] : map.codes) {
        const Eigen::Vector2d to_code = code.pose.t - pose.t;
        const double d = to_code.norm();
        if (d > params.max_view_distance_m || d == 0)
            continue;
        const double view = angleDiff(std::atan2(-to_code.y(), -to_code.x()), code.pose.theta);
        if (std::abs(view) > params.max_view_angle)
            continue;
        const double yaw = angleDiff(std::atan2(to_code.y(), to_code.x()), pose.theta);
        if (std::abs(yaw) > limit)
            continue;
        const double cost = codeViewCost(d, view);
        if (!best || cost < best->cost)
            best = CodeToLookAt{label, yaw, cost};
    }
    return best;
}

MarkerNavAction nextMarkerAction(const GlobalMap& map, const std::optional<Pose2>& pose,
                                 const Eigen::Vector2d& destination,
                                 const MarkerNavParams& params) {
    MarkerNavAction a;
    if (!pose) {
        a.kind = MarkerNavActionKind::Relocalize;
        return a;
    }
    a.expected_pose = *pose;
    if ((pose->t - destination).norm() <= params.arrival_tolerance_m) {
        a.kind = MarkerNavActionKind::Arrived;
        return a;
    }
    a.plan = planMarkerPath(map, *pose, destination, params.waypoint_tolerance_m);
    if (!a.plan) {
        a.kind = MarkerNavActionKind::NoPath;
        return a;
    }
    a.kind = MarkerNavActionKind::Move;
    const Eigen::Vector2d to_target = a.plan->target - pose->t;
    const double remaining = to_target.norm();
    a.turn = remaining > 0 ? angleDiff(std::atan2(to_target.y(), to_target.x()), pose->theta) : 0;
    a.distance = std::min(params.move_length, remaining);
    const double heading = wrapAngle(pose->theta + a.turn);
    a.expected_pose = Pose2(
        pose->t + a.distance * Eigen::Vector2d(std::cos(heading), std::sin(heading)), heading);
    if (const auto code = bestCodeToLookAt(map, a.expected_pose, params)) {
        a.head_yaw = code->head_yaw;
        a.look_at = code->label;
    }
    return a;
}

MarkerNavResult navigateMarkers(const GlobalMap& map, const std::optional<Pose2>& start_estimate,
                                const Eigen::Vector2d& destination, const MarkerNavParams& params,
                                const LookFn& look, const MoveFn& move, const ClockFn& clock) {
    MarkerNavResult r;
    const auto now = [&] { return clock ? clock() : 0.0; };
    const auto record = [&](const Pose2& p, const std::string& label, int look_index) {
        if (!r.estimates.empty())
            r.estimated_path_m += (p.t - r.estimates.back().pose.t).norm();
        r.estimates.push_back({r.moves, look_index, now(), p, label});
    };
    // One look; a fix is recorded.
    const auto lookAt = [&](double yaw) -> std::optional<Pose2> {
        const int index = r.looks++;
        const auto fix = localizeFromCodes(map, look(yaw));
        if (!fix)
            return std::nullopt;
        record(fix->pose, fix->label, index);
        return fix->pose;
    };
    const auto sweep = [&]() -> std::optional<Pose2> {
        ++r.sweeps;
        for (double yaw : sweepYaws(params))
            if (auto p = lookAt(yaw))
                return p;
        return std::nullopt;
    };

    std::optional<Pose2> estimate = start_estimate;
    if (estimate)
        record(*estimate, "", -1);
    int blind = 0;
    while (true) {
        const MarkerNavAction a = nextMarkerAction(map, estimate, destination, params);
        if (a.kind == MarkerNavActionKind::Arrived) {
            r.reached = true;
            r.arrived_blind = blind > 0;
            return r;
        }
        if (a.kind == MarkerNavActionKind::NoPath) {
            r.failure = "no observation-point path to the destination";
            return r;
        }
        if (a.kind == MarkerNavActionKind::Relocalize) {
            estimate = sweep();
            if (!estimate) {
                r.failure = "lost: no mapped code seen in a full head sweep";
                return r;
            }
            continue;
        }
        if (r.moves >= params.max_moves) {
            r.failure = "gave up after " + std::to_string(r.moves) + " moves";
            return r;
        }
        move(a.turn, a.distance);
        ++r.moves;
        r.commanded_path_m += a.distance;
        estimate = lookAt(a.head_yaw);
        if (!estimate)
            estimate = sweep();
        if (estimate) {
            blind = 0;
        } else if (blind < params.max_blind_moves) {
            // Walk on the commanded pose for a move or two: a code may come into view.
            ++blind;
            ++r.blind_moves;
            estimate = a.expected_pose;
        } else {
            r.failure =
                "lost: no mapped code seen after " + std::to_string(blind) + " moves without one";
            return r;
        }
    }
}

} // namespace waymark
