#pragma once

#include "lights/robot_map.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <vector>

namespace waymark {

// Rounds to a micrometre / microradian: files stay compact, and rounding twice changes nothing,
// so a map read back hashes to the same map_id.
inline double roundMicro(double v) {
    return std::round(v * 1e6) / 1e6;
}

// Returns trajectory rows as the [t, x, y, theta] arrays of docs/formats.md.
inline nlohmann::ordered_json trajectoryToJson(const std::vector<TrajectoryPoint>& rows) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const auto& p : rows)
        out.push_back({roundMicro(p.t), roundMicro(p.pose.x()), roundMicro(p.pose.y()),
                       roundMicro(p.pose.theta)});
    return out;
}

// Writes a light's "x", "y", "theta" members into `o`.
inline void putLightPose(nlohmann::ordered_json& o, const Pose2& pose) {
    o["x"] = roundMicro(pose.x());
    o["y"] = roundMicro(pose.y());
    o["theta"] = roundMicro(pose.theta);
}

} // namespace waymark
