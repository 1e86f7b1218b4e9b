#include "nav/light_correction.hpp"

#include "lights/pixel_ratio.hpp"
#include "nav/light_localizer.hpp"

#include <algorithm>
#include <cmath>

namespace waymark {

Gate correctionGate(const GateParams& p, double sinceFixMetres, double mapSpanMetres) {
    const double d = std::max(0.0, sinceFixMetres);
    // Two drifts part the estimate's heading from the one a light implies: the robot's since
    // the fix, and the learning drive's between the two records (the map's own bend). Only
    // the heading gate takes the second: a wider distance gate would reach the next light.
    const double m = std::max(0.0, mapSpanMetres);
    return {std::min(p.max_distance, p.distance + p.distance_per_m * d),
            std::min(p.max_angle, p.angle + p.angle_per_m * d + p.angle_per_map_m * m)};
}

const char* toString(MatchVerdict verdict) {
    switch (verdict) {
    case MatchVerdict::Accepted:
        return "accepted";
    case MatchVerdict::OutsideGate:
        return "outside-gate";
    case MatchVerdict::Ambiguous:
        return "ambiguous";
    case MatchVerdict::NoCandidate:
        return "no-candidate";
    }
    return "?";
}

namespace {

// The nearest of the poses implied by each candidate record, judged against the gate and the
// runner-up.
LightMatch chooseMatch(const std::vector<std::pair<size_t, Pose2>>& implied, const Pose2& estimate,
                       const RobotMap& map, const Gate& gate, double ambiguity) {
    LightMatch best;
    double second = INFINITY;
    std::optional<size_t> secondRecord;
    double bestDistance = INFINITY;
    for (const auto& [k, measured] : implied) {
        const double d = (measured.t - estimate.t).norm();
        if (d < bestDistance) {
            second = bestDistance, secondRecord = best.record;
            bestDistance = d;
            best.record = k;
            best.measured = measured;
        } else if (d < second) {
            second = d, secondRecord = k;
        }
    }
    if (!best.record)
        return best;
    best.distance = bestDistance;
    best.angle = std::abs(angleDiff(best.measured.theta, estimate.theta));
    if (best.distance > gate.distance || best.angle > gate.angle) {
        best.verdict = MatchVerdict::OutsideGate;
    } else if (secondRecord && second <= gate.distance && second - bestDistance < ambiguity &&
               (map.lights[*secondRecord].pose.t - map.lights[*best.record].pose.t).norm() >
                   ambiguity) {
        // Two different records both fit: taking either could put the robot a light off.
        best.verdict = MatchVerdict::Ambiguous;
        best.runner_up = secondRecord;
    } else {
        best.verdict = MatchVerdict::Accepted;
    }
    return best;
}

} // namespace

LightMatch matchLight(const LightDetection& detection, const Pose2& estimate, const RobotMap& map,
                      const std::vector<size_t>& candidates, const CameraIntrinsics& camera,
                      const Gate& gate, double ambiguity) {
    std::vector<std::pair<size_t, Pose2>> landmarks;
    for (size_t k : candidates)
        if (k < map.lights.size())
            landmarks.emplace_back(k, map.lights[k].pose);
    return matchLandmark(detection, estimate, map, landmarks, camera, gate, ambiguity);
}

LightMatch matchLandmark(const LightDetection& detection, const Pose2& estimate,
                         const RobotMap& map,
                         const std::vector<std::pair<size_t, Pose2>>& landmarks,
                         const CameraIntrinsics& camera, const Gate& gate, double ambiguity) {
    std::vector<std::pair<size_t, Pose2>> implied;
    for (const auto& [k, pose] : landmarks)
        if (k < map.lights.size())
            implied.emplace_back(
                k, poseFromLight(pose, detection, camera, map.metres_per_pixel, estimate.theta));
    return chooseMatch(implied, estimate, map, gate, ambiguity);
}

LightMatch matchEdge(const Eigen::Vector2d& centroidPx, const Pose2& estimate, const RobotMap& map,
                     const std::vector<size_t>& candidates, const CameraIntrinsics& camera,
                     const Gate& gate, double ambiguity) {
    // Where the seen part lies in the robot frame; its axis angle does not matter here.
    const Eigen::Vector2d rel = lightInRobotFrame(centroidPx, 0.0, camera, map.metres_per_pixel).t;
    const Eigen::Vector2d world = Eigen::Rotation2Dd(estimate.theta) * rel;
    std::vector<std::pair<size_t, Pose2>> implied;
    for (size_t k : candidates)
        if (k < map.lights.size())
            implied.emplace_back(k, Pose2(map.lights[k].pose.t - world, estimate.theta));
    return chooseMatch(implied, estimate, map, gate, ambiguity);
}

Pose2 acrossAxisOnly(const Pose2& estimate, const Pose2& measured, double axisTheta) {
    const Eigen::Vector2d axis(std::cos(axisTheta), std::sin(axisTheta));
    const Eigen::Vector2d d = measured.t - estimate.t;
    return {estimate.t + d - axis * axis.dot(d), measured.theta};
}

} // namespace waymark
