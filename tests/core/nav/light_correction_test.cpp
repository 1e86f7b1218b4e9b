#include "nav/light_correction.hpp"

#include "lights/pixel_ratio.hpp"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

// A map of three records along the x axis, 5 m apart, and the detection of a tube seen straight
// above a robot standing at `robot` (true pose).
struct LineOfLights {
    RobotMap map;
    CameraIntrinsics camera;
    LineOfLights() {
        map.metres_per_pixel = 0.005;
        for (int k = 0; k < 3; ++k) {
            RobotMapLight l;
            l.id = "l" + std::to_string(k + 1);
            l.pose = Pose2(Eigen::Vector2d(5.0 * k, 0.0), 0.0);
            map.lights.push_back(l);
        }
    }
    // The detection a robot at `robot` makes of record k: its pixel position inverted from
    // lightInRobotFrame, which is linear in the ratio.
    LightDetection seenFrom(const Pose2& robot, size_t k) const {
        const Pose2 rel = robot.inverse() * map.lights[k].pose;
        // Invert the pixel -> metres map, which is affine: probe it at two points.
        const Eigen::Vector2d c(camera.cx, camera.cy);
        const Pose2 at0 = lightInRobotFrame(c, 0.0, camera, map.metres_per_pixel);
        const Pose2 ax =
            lightInRobotFrame(c + Eigen::Vector2d(1, 0), 0.0, camera, map.metres_per_pixel);
        const Pose2 ay =
            lightInRobotFrame(c + Eigen::Vector2d(0, 1), 0.0, camera, map.metres_per_pixel);
        Eigen::Matrix2d m;
        m.col(0) = ax.t - at0.t, m.col(1) = ay.t - at0.t;
        LightDetection d;
        d.centroid_px = c + m.inverse() * (rel.t - at0.t);
        // The image angle that gives rel.theta: lightInRobotFrame maps it to at0.theta - angle
        // or + angle; take the sign that fits.
        for (double a : {rel.theta - at0.theta, at0.theta - rel.theta})
            if (std::abs(halfTurnDiff(
                    lightInRobotFrame(d.centroid_px, wrapHalfTurn(a), camera, map.metres_per_pixel)
                        .theta,
                    rel.theta)) < 1e-9)
                d.angle_image = wrapHalfTurn(a);
        return d;
    }
};

} // namespace

TEST(CorrectionGate, WidensWithTheDistanceDrivenSinceTheLastFixUpToItsLimit) {
    const GateParams p;
    const Gate g0 = correctionGate(p, 0.0);
    EXPECT_DOUBLE_EQ(g0.distance, p.distance);
    EXPECT_DOUBLE_EQ(g0.angle, p.angle);
    const Gate g4 = correctionGate(p, 4.0);
    EXPECT_DOUBLE_EQ(g4.distance, p.distance + 4.0 * p.distance_per_m);
    EXPECT_DOUBLE_EQ(g4.angle, p.angle + 4.0 * p.angle_per_m);
    const Gate far = correctionGate(p, 1000.0);
    EXPECT_DOUBLE_EQ(far.distance, p.max_distance);
    EXPECT_DOUBLE_EQ(far.angle, p.max_angle);
    EXPECT_DOUBLE_EQ(correctionGate(p, -3.0).distance, p.distance);
}

TEST(MatchLight, TakesTheLandmarkNearestTheEstimateAndItsPose) {
    const LineOfLights w;
    const Pose2 truth(Eigen::Vector2d(5.1, 0.2), 0.05);
    const LightDetection d = w.seenFrom(truth, 1);
    // The estimate 1.2 m behind and 0.5 m aside after a long drive without a fix.
    const Pose2 estimate(Eigen::Vector2d(3.9, 0.7), 0.15);
    const LightMatch m = matchLight(d, estimate, w.map, {0, 1, 2}, w.camera, Gate{2.0, 0.5});
    ASSERT_EQ(m.verdict, MatchVerdict::Accepted);
    ASSERT_TRUE(m.record);
    EXPECT_EQ(*m.record, 1u);
    EXPECT_NEAR((m.measured.t - truth.t).norm(), 0.0, 1e-6);
    EXPECT_NEAR(angleDiff(m.measured.theta, truth.theta), 0.0, 1e-6);
    EXPECT_NEAR(m.distance, (truth.t - estimate.t).norm(), 1e-6);
}

TEST(MatchLight, RefusesOutsideTheGateAndSaysWhy) {
    const LineOfLights w;
    const Pose2 truth(Eigen::Vector2d(5.0, 0.0), 0.0);
    const LightDetection d = w.seenFrom(truth, 1);
    const LightMatch far =
        matchLight(d, Pose2(Eigen::Vector2d(3.5, 0.0), 0.0), w.map, {1}, w.camera, Gate{1.0, 0.35});
    EXPECT_EQ(far.verdict, MatchVerdict::OutsideGate);
    EXPECT_NEAR(far.distance, 1.5, 1e-6);
    const LightMatch turned =
        matchLight(d, Pose2(Eigen::Vector2d(5.0, 0.0), 0.5), w.map, {1}, w.camera, Gate{1.0, 0.35});
    EXPECT_EQ(turned.verdict, MatchVerdict::OutsideGate);
    EXPECT_STREQ(toString(turned.verdict), "outside-gate");
    const LightMatch none = matchLight(d, truth, w.map, {}, w.camera, Gate{1.0, 0.35});
    EXPECT_EQ(none.verdict, MatchVerdict::NoCandidate);
    EXPECT_FALSE(none.record);
}

TEST(MatchLight, TwoRecordsThatFitAlikeAreAmbiguous) {
    LineOfLights w;
    w.map.lights[2].pose = Pose2(Eigen::Vector2d(6.4, 0.0), 0.0); // a second record 1.4 m on
    const Pose2 truth(Eigen::Vector2d(5.7, 0.0), 0.0);
    const LightDetection d = w.seenFrom(truth, 1);
    // The estimate halfway between what the two records imply.
    const LightMatch m = matchLight(d, Pose2(Eigen::Vector2d(6.4, 0.0), 0.0), w.map, {1, 2},
                                    w.camera, Gate{2.0, 0.5});
    EXPECT_EQ(m.verdict, MatchVerdict::Ambiguous);
    ASSERT_TRUE(m.runner_up);
}

TEST(MatchLight, TheHeadingsHalfTurnFollowsTheEstimate) {
    const LineOfLights w;
    const Pose2 truth(Eigen::Vector2d(5.0, 0.1), kPi - 0.05); // driving back along the line
    const LightDetection d = w.seenFrom(truth, 1);
    const LightMatch m = matchLight(d, Pose2(Eigen::Vector2d(5.2, 0.0), kPi - 0.3), w.map, {1},
                                    w.camera, Gate{1.0, 0.5});
    ASSERT_EQ(m.verdict, MatchVerdict::Accepted);
    EXPECT_NEAR(angleDiff(m.measured.theta, truth.theta), 0.0, 1e-6);
}

TEST(AcrossAxisOnly, MovesTheEstimateAcrossTheTubeAndTakesTheHeading) {
    const Pose2 estimate(Eigen::Vector2d(2.0, 1.0), 0.3);
    const Pose2 measured(Eigen::Vector2d(2.5, 0.2), 0.1);
    const Pose2 p = acrossAxisOnly(estimate, measured, 0.0); // tube along x
    EXPECT_NEAR(p.x(), 2.0, 1e-12);
    EXPECT_NEAR(p.y(), 0.2, 1e-12);
    EXPECT_NEAR(p.theta, 0.1, 1e-12);
    const Pose2 q = acrossAxisOnly(estimate, measured, kPi / 2); // tube along y
    EXPECT_NEAR(q.x(), 2.5, 1e-12);
    EXPECT_NEAR(q.y(), 1.0, 1e-12);
}

TEST(MatchLight, HeadingGateHoldsTwoPercentOdometryButNotACrossingTube) {
    // 4 m without a fix at 2 % noise: the heading has walked 0.1 rad/sqrt(m) * 2 = 0.2 rad (one
    // standard deviation), so 0.7 rad is within reach and a true light seen 0.7 rad off must be
    // taken (with 0.06 rad/m the gate was 0.59 rad and the robot was then lost, nested at
    // 1.5 %). A tube at right angles (a crossing's) stays outside even at the widest gate.
    const LineOfLights w;
    const Pose2 truth(Eigen::Vector2d(5.0, 0.0), 0.0);
    const LightDetection d = w.seenFrom(truth, 1);
    const Gate at4 = correctionGate(GateParams{}, 4.0);
    const LightMatch drifted =
        matchLight(d, Pose2(Eigen::Vector2d(5.0, 0.0), 0.7), w.map, {1}, w.camera, at4);
    EXPECT_EQ(drifted.verdict, MatchVerdict::Accepted) << toString(drifted.verdict);
    const Gate widest = correctionGate(GateParams{}, 100.0);
    const LightMatch crossing =
        matchLight(d, Pose2(Eigen::Vector2d(5.0, 0.0), 0.5 * kPi), w.map, {1}, w.camera, widest);
    EXPECT_EQ(crossing.verdict, MatchVerdict::OutsideGate);
}

// The map bends too: the learning drive's heading drifted between the record the estimate was
// fixed on and the one sought. Outback at 2 %: records 4 m apart differed by 0.41 rad, and the
// next tube, first seen 2.5 m after the last fix, was 0.74 rad off the estimate; a gate of
// 0.35 + 0.12 x 2.5 = 0.65 rad rejected it until the robot had left the corridor. Hand-worked:
// 0.35 + 0.12 x 2.5 + 0.12 x 4 = 1.13 rad; the distance gate does not take the map's span.
TEST(CorrectionGate, TheHeadingGateAlsoWidensWithTheMapBetweenTheTwoRecords) {
    const GateParams p;
    const Gate own = correctionGate(p, 2.5);
    const Gate withMap = correctionGate(p, 2.5, 4.0);
    EXPECT_NEAR(own.angle, 0.65, 1e-12);
    EXPECT_NEAR(withMap.angle, 1.13, 1e-12);
    EXPECT_DOUBLE_EQ(withMap.distance, own.distance);
    EXPECT_DOUBLE_EQ(correctionGate(p, 2.5, 1000.0).angle, p.max_angle);
    EXPECT_DOUBLE_EQ(correctionGate(p, 2.5, -4.0).angle, own.angle);

    const LineOfLights w;
    const Pose2 truth(Eigen::Vector2d(5.0, 0.0), 0.0);
    const LightDetection d = w.seenFrom(truth, 1);
    const Pose2 estimate(Eigen::Vector2d(5.0, 0.0), 0.74);
    EXPECT_EQ(matchLight(d, estimate, w.map, {1}, w.camera, own).verdict,
              MatchVerdict::OutsideGate);
    EXPECT_EQ(matchLight(d, estimate, w.map, {1}, w.camera, withMap).verdict,
              MatchVerdict::Accepted);
}

// What is seen of a tube cut short by the frame's border (a corner of it, no axis) implies
// the robot's position at the estimate's heading: the record's centre put where the seen part
// is. Hand-worked: heading 0.3 rad, seen part 1.5 m to the left and 0.4 m ahead.
TEST(MatchEdge, PutsTheRecordWhereTheSeenPartIsAtTheEstimatesHeading) {
    const LineOfLights w;
    const Pose2 estimate(Eigen::Vector2d(4.6, -0.9), 0.3);
    LightDetection seen = w.seenFrom(Pose2(Eigen::Vector2d(0, 0), 0.0), 0);
    // seenFrom(origin, l1 at the origin) is the image centre; move it to (0.4, 1.5) m.
    const Pose2 at0 = lightInRobotFrame(seen.centroid_px, 0.0, w.camera, w.map.metres_per_pixel);
    ASSERT_NEAR(at0.t.norm(), 0.0, 1e-9);
    const Eigen::Vector2d rel(0.4, 1.5);
    const Eigen::Vector2d px =
        robotAxesToPixel(rel / w.map.metres_per_pixel, w.camera); // undistorted pixels
    const LightMatch m = matchEdge(px, estimate, w.map, {0, 1, 2}, w.camera, Gate{2.0, kPi});
    ASSERT_EQ(m.verdict, MatchVerdict::Accepted);
    ASSERT_TRUE(m.record);
    EXPECT_EQ(*m.record, 1u); // l2 at (5, 0)
    const Eigen::Vector2d expected = Eigen::Vector2d(5.0, 0.0) - Eigen::Rotation2Dd(0.3) * rel;
    EXPECT_NEAR((m.measured.t - expected).norm(), 0.0, 1e-9);
    // 5 - (0.4 cos 0.3 - 1.5 sin 0.3), -(0.4 sin 0.3 + 1.5 cos 0.3)
    EXPECT_NEAR(m.measured.x(), 5.061146, 1e-6);
    EXPECT_NEAR(m.measured.y(), -1.551212, 1e-6);
    EXPECT_DOUBLE_EQ(m.measured.theta, 0.3);
    // Beyond the gate it is refused: a corner of a tube is no licence to jump far.
    EXPECT_EQ(matchEdge(px, estimate, w.map, {0, 1, 2}, w.camera, Gate{0.5, kPi}).verdict,
              MatchVerdict::OutsideGate);
}
