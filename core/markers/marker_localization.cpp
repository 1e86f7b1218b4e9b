#include "markers/marker_localization.hpp"

#include "markers/code_visibility.hpp"

#include <cmath>
#include <limits>

namespace waymark {

Pose2 robotPoseFromCode(const Pose2& code_in_body, const Pose2& code_in_map) {
    return code_in_map * code_in_body.inverse();
}

double codeViewCost(double distance_m, double view_angle) {
    const double c = std::cos(view_angle);
    // cos 84 deg: nearly edge-on, the pose is meaningless there.
    if (c < 0.1)
        return std::numeric_limits<double>::infinity();
    return distance_m / c;
}

std::optional<MarkerFix> localizeFromCodes(const GlobalMap& map,
                                           const std::vector<CodeInBody>& seen) {
    std::optional<MarkerFix> best;
    double best_cost = std::numeric_limits<double>::infinity();
    for (const auto& s : seen) {
        auto it = map.codes.find(s.label);
        if (it == map.codes.end())
            continue;
        const double distance = s.pose.t.norm();
        // The robot (body origin) seen from the code: direction -t, against the face normal.
        const double view = codeViewAngle(s.pose.t, s.pose.theta);
        const double cost = codeViewCost(distance, view);
        if (!(cost < best_cost))
            continue;
        best_cost = cost;
        best = MarkerFix{robotPoseFromCode(s.pose, it->second.pose), s.label, distance, view};
    }
    return best;
}

} // namespace waymark
