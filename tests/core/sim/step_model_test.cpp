#include "sim/robot_clock.hpp"
#include "sim/step_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace waymark;

// Without wear the robot moves exactly as commanded, and its odometry agrees.
TEST(StepModel, ZeroWearGivesTheCommandedMotion) {
    StepModel robot({}, {0.1, 0.5}, 1);
    Pose2 truth(1.0, 2.0, 0.3), odo = truth;
    const MoveCommand cmds[] = {{0.5, 0.4}, {-1.0, 0.2}, {0.0, 1.0}, {2.0, 0.0}};
    for (const auto& c : cmds) {
        const MoveResult r = robot.move(truth, odo, c);
        const Pose2 expected = applyMove(truth, c.turn, c.distance);
        EXPECT_NEAR((r.truth.t - expected.t).norm(), 0.0, 1e-12);
        EXPECT_NEAR(r.truth.theta, expected.theta, 1e-12);
        EXPECT_NEAR((r.odometry.t - r.truth.t).norm(), 0.0, 1e-12);
        EXPECT_NEAR(r.duration_s, std::abs(c.turn) / 0.5 + c.distance / 0.1, 1e-12);
        truth = r.truth;
        odo = r.odometry;
    }
    EXPECT_NEAR(applyMove(Pose2(0, 0, 0), 0.5 * M_PI, 1.0).y(), 1.0, 1e-12);
}

// A heading bias turns the robot by the bias on every move, while its odometry says it went
// straight; a distance scale stretches every step.
TEST(StepModel, BiasShiftsHeadingPerMove) {
    RobotWear wear;
    wear.heading_bias = 0.02;
    wear.distance_scale = 1.1;
    StepModel robot(wear, {}, 3);
    Pose2 truth, odo;
    for (int i = 1; i <= 10; ++i) {
        const MoveResult r = robot.move(truth, odo, {0.0, 0.3});
        EXPECT_NEAR(r.truth.theta, 0.02 * i, 1e-12);
        EXPECT_NEAR((r.truth.t - truth.t).norm(), 0.33, 1e-12);
        EXPECT_NEAR(r.odometry.theta, 0.0, 1e-12);
        truth = r.truth;
        odo = r.odometry;
    }
    EXPECT_NEAR(odo.x(), 3.0, 1e-12);
}

// Over many moves the heading and distance errors have the wear's means and deviations
// (fixed seed; bounds are several standard errors wide).
TEST(StepModel, NoiseStatisticsMatchTheWear) {
    RobotWear wear{0.01, 0.05, 0.95, 0.08};
    StepModel robot(wear, {}, 12345);
    const int n = 20000;
    double sumH = 0, sumH2 = 0, sumS = 0, sumS2 = 0;
    for (int i = 0; i < n; ++i) {
        const MoveResult r = robot.move(Pose2(), Pose2(), {0.3, 0.5});
        const double dh = wrapAngle(r.truth.theta - 0.3);
        // Walked distance along the new heading over the commanded distance: the scale.
        const double s =
            r.truth.t.dot(Eigen::Vector2d(std::cos(r.truth.theta), std::sin(r.truth.theta))) / 0.5;
        sumH += dh;
        sumH2 += dh * dh;
        sumS += s;
        sumS2 += s * s;
    }
    const double meanH = sumH / n, sdH = std::sqrt(sumH2 / n - meanH * meanH);
    const double meanS = sumS / n, sdS = std::sqrt(sumS2 / n - meanS * meanS);
    EXPECT_NEAR(meanH, 0.01, 4 * 0.05 / std::sqrt(n));
    EXPECT_NEAR(sdH, 0.05, 0.05 * 0.03);
    EXPECT_NEAR(meanS, 0.95, 4 * 0.08 / std::sqrt(n));
    EXPECT_NEAR(sdS, 0.08, 0.08 * 0.03);
}

// The same seed gives the same walk; the robot clock counts moves and image time.
TEST(StepModel, SeededAndTimed) {
    RobotWear wear{0.0, 0.1, 1.0, 0.1};
    StepModel a(wear, {}, 9), b(wear, {}, 9);
    for (int i = 0; i < 5; ++i) {
        const MoveResult ra = a.move(Pose2(), Pose2(), {0.1, 0.3});
        const MoveResult rb = b.move(Pose2(), Pose2(), {0.1, 0.3});
        EXPECT_EQ(ra.truth.theta, rb.truth.theta);
        EXPECT_EQ(ra.truth.x(), rb.truth.x());
    }
    RobotClock measured;
    measured.advance(2.0);
    EXPECT_DOUBLE_EQ(measured.chargeImage(12.5), 0.0125);
    EXPECT_DOUBLE_EQ(measured.now(), 2.0125);
    RobotClock fixed(100.0);
    fixed.chargeImage(3.0);
    fixed.advance(-1.0); // ignored
    EXPECT_DOUBLE_EQ(fixed.now(), 0.1);
}
