#include "sim/diff_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace waymark;

namespace {
RobotSpec spec(double left, double right, double noise) {
    RobotSpec s;
    s.wheel_base = 0.4;
    s.odometry = {left, right, noise};
    return s;
}

// Drives `metres` straight ahead at 0.4 m/s and returns the robot.
DiffDriveRobot driveStraight(const RobotSpec& s, double metres, unsigned seed) {
    DiffDriveRobot robot(s, Pose2(), seed);
    const double dt = 0.05, v = 0.4;
    const int steps = static_cast<int>(std::round(metres / (v * dt)));
    for (int i = 0; i < steps; ++i)
        robot.step(v, 0.0, dt);
    return robot;
}
} // namespace

TEST(DiffDrive, TruePoseFollowsTheCommandExactly) {
    DiffDriveRobot robot(spec(1.05, 0.95, 0.05), Pose2(), 1);
    // A quarter circle of radius 2 m: v = 0.4, w = 0.2 for pi/2 / 0.2 s.
    const int steps = 1000;
    const double dt = (kPi / 2) / 0.2 / steps;
    for (int i = 0; i < steps; ++i)
        robot.step(0.4, 0.2, dt);
    EXPECT_NEAR(robot.truePose().x(), 2.0, 1e-6);
    EXPECT_NEAR(robot.truePose().y(), 2.0, 1e-6);
    EXPECT_NEAR(robot.truePose().theta, kPi / 2, 1e-9);
}

TEST(OdometryModel, WheelScaleFactorsBendTheEstimate) {
    // Left wheel over-reads by 1 %, right under-reads by 1 %: over 10 m the estimate turns
    // right by (0.99 - 1.01) * 10 / 0.4 = -0.5 rad, with no noise at all.
    const DiffDriveRobot robot = driveStraight(spec(1.01, 0.99, 0.0), 10.0, 1);
    EXPECT_NEAR(robot.truePose().x(), 10.0, 1e-9);
    EXPECT_NEAR(robot.odometryPose().theta, -0.5, 1e-9);
    // Arc of length 10 m turning 0.5 rad: chord 2 R sin(0.25) with R = 20.
    EXPECT_NEAR(robot.odometryPose().t.norm(), 40.0 * std::sin(0.25), 1e-6);
}

TEST(OdometryModel, NoiseGrowsWithTheSquareRootOfDistance) {
    // Measure 9 m of straight travel in 2 cm steps, 600 times: the measured distance (mean of
    // both wheels) has sd noise * sqrt(d) = 0.06 m, the heading 2 * noise * sqrt(d) / b = 0.3 rad.
    const double noise = 0.02, distance = 9.0, step = 0.02, b = 0.4;
    const int runs = 600;
    std::vector<double> along, heading;
    for (int i = 0; i < runs; ++i) {
        OdometryModel model({1.0, 1.0, noise}, 1000 + i);
        double d = 0, th = 0;
        for (int k = 0; k < static_cast<int>(distance / step); ++k) {
            const auto [l, r] = model.measure(step, step);
            d += 0.5 * (l + r);
            th += (r - l) / b;
        }
        along.push_back(d - distance);
        heading.push_back(th);
    }
    auto stats = [](const std::vector<double>& v) {
        double m = 0, s = 0;
        for (double x : v)
            m += x;
        m /= v.size();
        for (double x : v)
            s += (x - m) * (x - m);
        return std::pair{m, std::sqrt(s / (v.size() - 1))};
    };
    const auto [meanAlong, sdAlong] = stats(along);
    const auto [meanHeading, sdHeading] = stats(heading);
    EXPECT_NEAR(sdAlong, noise * std::sqrt(distance), 0.1 * noise * std::sqrt(distance));
    EXPECT_NEAR(sdHeading, 2 * noise * std::sqrt(distance) / b, 0.1 * 0.3);
    EXPECT_NEAR(meanAlong, 0.0, 4 * sdAlong / std::sqrt(runs));
    EXPECT_NEAR(meanHeading, 0.0, 4 * sdHeading / std::sqrt(runs));
}

TEST(OdometryModel, SameSeedSameDrift) {
    const auto a = driveStraight(spec(1.0, 1.0, 0.03), 5.0, 42);
    const auto b = driveStraight(spec(1.0, 1.0, 0.03), 5.0, 42);
    const auto c = driveStraight(spec(1.0, 1.0, 0.03), 5.0, 43);
    EXPECT_EQ(a.odometryPose().x(), b.odometryPose().x());
    EXPECT_EQ(a.odometryPose().theta, b.odometryPose().theta);
    EXPECT_NE(a.odometryPose().theta, c.odometryPose().theta);
}
