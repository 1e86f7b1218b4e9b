#include "lights/loop_closing.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace waymark;

namespace {

// A robot map of a walk over `corners` (closed polygons repeat the first corner), sampled every
// `step` metres, whose odometry heading drifts by `bias` rad per metre. A light is recorded at
// every corner, oriented along the outgoing side, labelled with the corner's name.
struct Synthetic {
    RobotMap map;
    std::vector<Eigen::Vector2d> truth; // true position of every row
};

Synthetic drivePolygon(const std::vector<Eigen::Vector2d>& corners, double bias, double step = 0.1,
                       const std::vector<std::string>& names = {}) {
    Synthetic s;
    Eigen::Vector2d odo = corners[0];
    double travelled = 0, t = 0;
    auto push = [&](const Eigen::Vector2d& truePos, double trueHeading) {
        s.map.trajectory.push_back({t, Pose2(odo, wrapAngle(trueHeading + bias * travelled))});
        s.truth.push_back(truePos);
        t += 0.25;
    };
    for (size_t c = 0; c + 1 < corners.size(); ++c) {
        const Eigen::Vector2d a = corners[c], b = corners[c + 1];
        const double heading = std::atan2((b - a).y(), (b - a).x());
        const int n = static_cast<int>(std::round((b - a).norm() / step));
        // The light at corner c, recorded at the first row of the side leaving it.
        push(a, heading);
        RobotMapLight l;
        l.id = "l" + std::to_string(s.map.lights.size() + 1);
        const size_t row = s.map.trajectory.size() - 1;
        l.index = row;
        const double odoHeading = s.map.trajectory[row].pose.theta;
        l.pose = Pose2(odo, wrapHalfTurn(odoHeading));
        if (!names.empty()) l.crossing = names[c];
        s.map.lights.push_back(l);
        for (int i = 1; i <= n; ++i) {
            const Eigen::Vector2d d = (b - a) / n;
            odo += Eigen::Rotation2Dd(bias * travelled) * d;
            travelled += d.norm();
            push(a + d * i, heading);
        }
    }
    // The final corner's light (closing record).
    const size_t row = s.map.trajectory.size() - 1;
    RobotMapLight l;
    l.id = "l" + std::to_string(s.map.lights.size() + 1);
    l.index = row;
    const Eigen::Vector2d prev = corners[corners.size() - 2], last = corners.back();
    const double lastHeading = std::atan2((last - prev).y(), (last - prev).x());
    // Orientation of the light as a second pass would see it: along the first side.
    const Eigen::Vector2d first = corners[1] - corners[0];
    const double firstHeading = std::atan2(first.y(), first.x());
    l.pose = Pose2(odo, wrapHalfTurn(s.map.trajectory[row].pose.theta + (firstHeading - lastHeading)));
    if (!names.empty()) l.crossing = names.back();
    s.map.lights.push_back(l);
    s.map.map_id = computeMapId(s.map);
    return s;
}

const std::vector<Eigen::Vector2d> kSquare = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}};

} // namespace

TEST(LoopClosing, SquareWithHeadingBiasClosesExactly) {
    // 0.01 rad/m over 40 m: the end heading is off by 0.4 rad and the loop gapes open.
    const Synthetic s = drivePolygon(kSquare, 0.01);
    const auto& lights = s.map.lights;
    ASSERT_GT((lights.back().pose.t - lights.front().pose.t).norm(), 2.5);
    const UserMap u = closeLoops(s.map, {{lights.front().id, lights.back().id}});
    ASSERT_EQ(u.cycles.size(), 1u);
    EXPECT_EQ(u.cycles[0].p, 0);
    EXPECT_NEAR(u.cycles[0].heading_change, -0.4, 1e-9);
    // Eq. 1 undoes a constant drift per metre exactly: the square comes back, eq. 2 has nothing
    // left to do.
    EXPECT_LT(u.cycles[0].offset_m, 1e-9);
    for (size_t i = 0; i < s.truth.size(); ++i)
        ASSERT_LT((u.trajectory[i].pose.t - s.truth[i]).norm(), 1e-9) << "row " << i;
    // The two records are one light now.
    EXPECT_EQ(u.lights.size(), lights.size() - 1);
    EXPECT_EQ(u.lights.front().instances.size(), 2u);
}

TEST(LoopClosing, LongDriftNeedsAHalfTurnCount) {
    // 0.04 rad/m over 40 m: the heading is off by 1.6 rad, more than the pi/2 the lights'
    // symmetry can tell apart, so theta_s - theta_e wraps and only p = -1 recovers the phase.
    const Synthetic s = drivePolygon(kSquare, 0.04);
    const auto& lights = s.map.lights;
    const UserMap u = closeLoops(s.map, {{lights.front().id, lights.back().id}});
    ASSERT_EQ(u.cycles.size(), 1u);
    EXPECT_EQ(u.cycles[0].p, -1);
    EXPECT_NEAR(u.cycles[0].heading_change, -1.6, 1e-9);
    for (size_t i = 0; i < s.truth.size(); ++i)
        ASSERT_LT((u.trajectory[i].pose.t - s.truth[i]).norm(), 1e-9) << "row " << i;
}
