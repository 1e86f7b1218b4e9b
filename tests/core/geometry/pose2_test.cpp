#include "geometry/pose2.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace waymark;

TEST(Angles, WrapAngleIntoHalfOpenRange) {
    EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
    EXPECT_NEAR(wrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
    EXPECT_NEAR(wrapAngle(-3 * kPi / 2), kPi / 2, 1e-12);
    EXPECT_NEAR(wrapAngle(kPi), -kPi, 1e-12);
    EXPECT_NEAR(wrapAngle(7 * kPi + 0.1), -kPi + 0.1, 1e-9);
}

TEST(Angles, HalfTurnTreatsOppositeDirectionsAsOne) {
    EXPECT_NEAR(wrapHalfTurn(kPi), 0.0, 1e-12);
    EXPECT_NEAR(wrapHalfTurn(kPi + 0.2), 0.2, 1e-12);
    EXPECT_NEAR(wrapHalfTurn(3 * kPi / 4), -kPi / 4, 1e-12);
    EXPECT_NEAR(halfTurnDiff(0.1, kPi - 0.1), 0.2, 1e-12);
    EXPECT_NEAR(resolveHalfTurn(0.05, 3.0), kPi + 0.05, 1e-12);
}

TEST(Pose2, ComposeAndTransformPoint) {
    const Pose2 a(1.0, 2.0, kPi / 2);
    const Pose2 b(3.0, 0.0, kPi / 2);
    const Pose2 c = a * b;
    EXPECT_NEAR(c.x(), 1.0, 1e-12);
    EXPECT_NEAR(c.y(), 5.0, 1e-12);
    EXPECT_NEAR(c.theta, -kPi, 1e-12); // pi wraps to -pi
    const Eigen::Vector2d p = a * Eigen::Vector2d(1.0, 0.0);
    EXPECT_NEAR(p.x(), 1.0, 1e-12);
    EXPECT_NEAR(p.y(), 3.0, 1e-12);
}

TEST(Pose2, InverseAndRelativePoseOnRandomPoses) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-10, 10), a(-kPi, kPi);
    for (int i = 0; i < 200; ++i) {
        const Pose2 p(u(rng), u(rng), a(rng)), q(u(rng), u(rng), a(rng));
        const Pose2 id = p.inverse() * p;
        EXPECT_NEAR(id.t.norm(), 0.0, 1e-9);
        EXPECT_NEAR(std::abs(wrapAngle(id.theta)), 0.0, 1e-9);
        const Pose2 back = p * relativePose(p, q);
        EXPECT_NEAR((back.t - q.t).norm(), 0.0, 1e-9);
        EXPECT_NEAR(angleDiff(back.theta, q.theta), 0.0, 1e-9);
        // The homogeneous matrix agrees with composition.
        const Eigen::Matrix3d m = p.matrix() * q.matrix();
        EXPECT_NEAR((m - (p * q).matrix()).norm(), 0.0, 1e-9);
    }
}
