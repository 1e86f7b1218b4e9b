#include "markers/marker_localization.hpp"

#include "geometry/rigid_fit.hpp"
#include "markers/code_visibility.hpp"

#include <Eigen/Geometry>

#include <algorithm>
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

Pose2 refinePoseFromCodes(const GlobalMap& map, const std::vector<CodeInBody>& seen,
                          const Pose2& start, const FixNoise& noise) {
    struct Obs {
        Eigen::Vector2d p; // code position in the body frame, as seen
        double yaw;        // its face yaw in the body frame, as seen
        Pose2 q;           // its mapped pose
        Eigen::Matrix2d wp;
        double wa;
    };
    std::vector<Obs> obs;
    for (const auto& s : seen) {
        auto it = map.codes.find(s.label);
        if (it == map.codes.end())
            continue;
        const double d = s.pose.t.norm();
        const double view = std::abs(codeViewAngle(s.pose.t, s.pose.theta));
        if (d == 0 || !std::isfinite(codeViewCost(d, view)))
            continue;
        const Eigen::Vector2d u = s.pose.t / d, v(-u.y(), u.x());
        const double sr = noise.position_sd_m + noise.range_sd_per_m * d;
        const double sl = noise.position_sd_m + noise.lateral_sd_per_m * d;
        const double sa = noise.angle_sd_rad + noise.frontal_angle_sd_rad *
                                                   std::exp(-view / noise.frontal_view_rad) *
                                                   std::clamp(d - noise.frontal_from_m, 0.0, 1.5);
        obs.push_back({s.pose.t, s.pose.theta, it->second.pose,
                       u * u.transpose() / (sr * sr) + v * v.transpose() / (sl * sl),
                       1.0 / (sa * sa)});
    }
    if (obs.size() < 2)
        return start;
    Pose2 x = start;
    // Codes at least half a metre apart: start from their positions (a rigid fit), which hold
    // the heading better than the one face `start` came from, when that face is a mirror most.
    std::vector<Eigen::Vector2d> body, mapped;
    for (const Obs& o : obs) {
        body.push_back(o.p);
        mapped.push_back(o.q.t);
    }
    if (const auto fit = rigidFit(body, mapped, 0.5))
        x = *fit;
    for (int iter = 0; iter < 8; ++iter) {
        const double c = std::cos(x.theta), sn = std::sin(x.theta);
        Eigen::Matrix2d rt;
        rt << c, sn, -sn, c; // R(theta)^T
        Eigen::Matrix2d drt;
        drt << -sn, c, -c, -sn; // its derivative
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
        Eigen::Vector3d g = Eigen::Vector3d::Zero();
        for (const Obs& o : obs) {
            const Eigen::Vector2d rel = o.q.t - x.t;
            const Eigen::Vector2d rp = o.p - rt * rel;
            Eigen::Matrix<double, 2, 3> jp;
            jp.leftCols<2>() = -rt;
            jp.col(2) = drt * rel;
            // The face as read or as its mirror, whichever is nearer (a small code's face flips
            // to the other side of the line of sight); one that fits neither weighs less the
            // farther it is (Cauchy): at full weight a flipped face turns the fix, and a
            // centimetre per metre of the codes' distance with it.
            const double expected = wrapAngle(o.q.theta - x.theta);
            const double asRead = angleDiff(o.yaw, expected);
            const double mirrored = angleDiff(mirroredFaceYaw(o.p, o.yaw), expected);
            const double ra = std::abs(mirrored) < std::abs(asRead) ? mirrored : asRead;
            const double wa =
                o.wa / (1.0 + ra * ra * o.wa / (noise.face_outlier_sd * noise.face_outlier_sd));
            Eigen::RowVector3d ja(0, 0, -1);
            h += jp.transpose() * o.wp * jp + ja.transpose() * wa * ja;
            g += jp.transpose() * o.wp * rp + ja.transpose() * wa * ra;
        }
        const Eigen::Vector3d step = h.ldlt().solve(g);
        if (!step.allFinite())
            return start;
        x = Pose2(x.t + step.head<2>(), wrapAngle(x.theta + step(2)));
        if (step.squaredNorm() < 1e-12)
            break;
    }
    return x;
}

std::optional<MarkerFix> localizeFromCodes(const GlobalMap& map,
                                           const std::vector<CodeInBody>& seen, bool refine) {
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
    if (best && refine)
        best->pose = refinePoseFromCodes(map, seen, best->pose);
    return best;
}

std::optional<MarkerFix> mirroredFix(const GlobalMap& map, const std::vector<CodeInBody>& seen,
                                     const MarkerFix& fix, bool refine) {
    const auto it = map.codes.find(fix.label);
    const auto s = std::find_if(seen.begin(), seen.end(),
                                [&](const CodeInBody& c) { return c.label == fix.label; });
    if (it == map.codes.end() || s == seen.end())
        return std::nullopt;
    const Pose2 twin(s->pose.t, mirroredFaceYaw(s->pose.t, s->pose.theta));
    MarkerFix out{robotPoseFromCode(twin, it->second.pose), fix.label, fix.distance_m,
                  codeViewAngle(twin.t, twin.theta)};
    if (refine)
        out.pose = refinePoseFromCodes(map, seen, out.pose);
    return out;
}

} // namespace waymark
