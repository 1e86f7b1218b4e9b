#include "synthetic_marker_world.hpp"

#include <cmath>

namespace waymark::testing {

CameraIntrinsics pinholeHeadCamera() {
    CameraIntrinsics c;
    c.width = 1280;
    c.height = 960;
    c.fx = 0.5 * 1280 / std::tan(0.5 * 60.9 * kPi / 180);
    c.fy = 0.5 * 960 / std::tan(0.5 * 47.6 * kPi / 180);
    c.cx = 639.5;
    c.cy = 479.5;
    c.k1 = c.k2 = c.p1 = c.p2 = c.k3 = 0;
    return c;
}

bool codeVisibleFrom(const WorldCode& code, const Eigen::Vector2d& from, double max_distance,
                     double max_view_angle) {
    const Eigen::Vector2d to_viewer = from - code.pose.t;
    if (to_viewer.norm() > max_distance)
        return false;
    const double view = angleDiff(std::atan2(to_viewer.y(), to_viewer.x()), code.pose.theta);
    return std::abs(view) <= max_view_angle;
}

LocalMap localMapFromWorld(const std::string& name, const Pose2& point,
                           const std::vector<WorldCode>& codes, double max_distance,
                           double max_view_angle) {
    LocalMap m;
    m.observation_point = name;
    for (const auto& c : codes) {
        if (!codeVisibleFrom(c, point.t, max_distance, max_view_angle))
            continue;
        MappedCode mc;
        mc.label = c.label;
        mc.pose = point.inverse() * c.pose;
        mc.height_m = c.height;
        mc.size_m = c.size;
        mc.samples = 15;
        m.codes.push_back(mc);
    }
    return m;
}

std::vector<CodeInBody> codesSeen(const Pose2& robot, double head_yaw,
                                  const std::vector<WorldCode>& codes, double hfov,
                                  double max_distance, double max_view_angle) {
    std::vector<CodeInBody> out;
    for (const auto& c : codes) {
        if (!codeVisibleFrom(c, robot.t, max_distance, max_view_angle))
            continue;
        const Pose2 in_body = robot.inverse() * c.pose;
        const double bearing = std::atan2(in_body.y(), in_body.x());
        if (std::abs(angleDiff(bearing, head_yaw)) > 0.5 * hfov)
            continue;
        out.push_back({c.label, in_body});
    }
    return out;
}

std::vector<WorldCode> corridorCodes() {
    const double w = 1.1; // half width
    return {{"A01", Pose2(1.0, w, -kPi / 2)}, {"A02", Pose2(2.0, -w, kPi / 2)},
            {"A03", Pose2(3.0, w, -kPi / 2)}, {"A04", Pose2(4.0, -w, kPi / 2)},
            {"A05", Pose2(5.0, w, -kPi / 2)}, {"A06", Pose2(0.5, -w, kPi / 2)},
            {"A07", Pose2(6.0, 0.0, kPi)}};
}

std::vector<std::pair<std::string, Pose2>> corridorPoints() {
    return {{"start", Pose2(0.3, 0.0, 0.0)}, {"P2", Pose2(1.5, 0.2, 0.1)},
            {"P3", Pose2(2.5, -0.1, -0.2)},  {"P4", Pose2(3.5, 0.0, 0.0)},
            {"P5", Pose2(4.5, 0.1, 0.3)},    {"end", Pose2(5.4, 0.0, 0.0)}};
}

MappedCode mappedCode(const std::string& label, double x, double y, double face) {
    MappedCode c;
    c.label = label;
    c.pose = Pose2(x, y, face);
    c.size_m = 0.08;
    c.samples = 15;
    return c;
}

} // namespace waymark::testing
