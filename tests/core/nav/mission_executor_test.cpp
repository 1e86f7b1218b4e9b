#include "nav/mission_executor.hpp"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

// A straight corridor along x with lights at 5 m and 10 m, and a mission down it.
struct Corridor {
    RobotMap map;
    Mission mission;
    Corridor() {
        for (int i = 0; i <= 150; ++i)
            map.trajectory.push_back({i * 0.25, Pose2(i * 0.1, 0.0, 0.0)});
        map.lights.push_back({"l1", Pose2(5.0, 0.0, 0.0), 50, std::nullopt, std::nullopt});
        map.lights.push_back({"l2", Pose2(10.0, 0.0, 0.0), 100, std::nullopt, std::nullopt});
        mission.steps.push_back(
            SegmentStep{Eigen::Vector2d(0, 0), Eigen::Vector2d(15, 0), 0, {"l1", "l2"}});
    }
};

// Starts the executor's first segment with the estimate at the corridor's start.
void start(MissionExecutor& ex, PoseEstimator& est) {
    est.addOdometry(0.0, Pose2(0, 0, 0));
    ex.control(est);
}

} // namespace

TEST(MissionExecutor, AFixedLightStaysWantedUntilTheRobotLeavesIt) {
    // The last correction from a light is taken as the robot leaves it, not as it comes: the
    // odometry-only stretch to the next light (or the goal) is shorter by the view box.
    Corridor c;
    MissionExecutor ex(c.mission, c.map);
    PoseEstimator est;
    start(ex, est);
    const double box = ex.params().view_ahead;
    EXPECT_FALSE(ex.wantedLight(Pose2(5.0 - box - 0.1, 0, 0)));
    ASSERT_EQ(ex.wantedLight(Pose2(5.0 - box + 0.1, 0, 0)), 0u);
    ex.markFixed(0);
    // Fixed, it stays wanted while the camera still sees it: inside the footprint, and past
    // it while the images still show the tube's axis.
    const double seen = ex.params().footprint_ahead;
    EXPECT_EQ(ex.wantedLight(Pose2(5.0, 0, 0)), 0u);
    EXPECT_EQ(ex.wantedLight(Pose2(5.0 + seen - 0.1, 0, 0)), 0u);
    EXPECT_EQ(ex.wantedLight(Pose2(5.0 + seen + 0.1, 0, 0)), 0u);
    EXPECT_FALSE(ex.wantedLight(Pose2(5.0 + 2 * seen + 0.1, 0, 0)));
    EXPECT_TRUE(ex.leaving(0));
    ex.markInView(0, false); // an image no longer shows its axis
    EXPECT_EQ(ex.wantedLight(Pose2(5.0 + seen - 0.1, 0, 0)), 0u);
    EXPECT_FALSE(ex.wantedLight(Pose2(5.0 + seen + 0.1, 0, 0)));
    // A light not fixed yet comes first: the next one once it is in view.
    ASSERT_EQ(ex.wantedLight(Pose2(10.0 - box + 0.1, 0, 0)), 1u);
}

// Tsukuba at 2 %, seeds 8 and 10: turned at a crossing, the robot went on watching the
// crossing's tube, now across its way, as it left the frame's back edge as a thin strip; the
// strip's centroid, the frame's and not the tube's, pulled the estimate 1.9 m off the line.
TEST(MissionExecutor, ATubeAcrossTheWayIsNotWatchedPastTheFootprint) {
    Corridor c;
    MissionExecutor ex(c.mission, c.map);
    PoseEstimator est;
    start(ex, est);
    ex.markFixed(0);
    const double seen = ex.params().footprint_ahead;
    // Heading up, across the tube (which lies along x): the tube behind the robot.
    const Pose2 turned(5.0, seen + 0.1, kPi / 2);
    EXPECT_FALSE(ex.wantedLight(turned));
    EXPECT_EQ(ex.wantedLight(Pose2(5.0, seen - 0.1, kPi / 2)), 0u); // inside the footprint
    // Down the tube's axis, either way round, it is watched.
    EXPECT_EQ(ex.wantedLight(Pose2(5.0 + seen + 0.1, 0.0, 0.0)), 0u);
    EXPECT_EQ(ex.wantedLight(Pose2(5.0 - seen - 0.1, 0.0, kPi)), 0u);
}

TEST(MissionExecutor, ALightOnlyDealtWithIsNotLookedForAgain) {
    Corridor c;
    MissionExecutor ex(c.mission, c.map);
    PoseEstimator est;
    start(ex, est);
    ex.markUsed(0); // e.g. the record another detection stood for
    EXPECT_FALSE(ex.wantedLight(Pose2(5.0, 0, 0)));
    // Used lights are not "passed unseen"; l2, left behind without a fix, is, once.
    EXPECT_TRUE(ex.takePassed(Pose2(6.0, 0, 0), 0.0).empty());
    EXPECT_EQ(ex.takePassed(Pose2(11.0, 0, 0), 0.0), std::vector<size_t>{1});
    EXPECT_TRUE(ex.takePassed(Pose2(11.2, 0, 0), 0.0).empty());
}

// Issue "lights at real-world odometry", 2 % noise: a robot 1.9 m off the line saw the next
// tube only cut short by the frame's side. Pulled toward it, the estimate put the tube beside
// the view box, no image was taken again and the robot drove on lost (Tsukuba, seed 10).
TEST(MissionExecutor, ALightSightedAtTheFramesBorderStaysWantedWhileTheCameraSeesIt) {
    Corridor c;
    MissionExecutor ex(c.mission, c.map);
    PoseEstimator est;
    start(ex, est);
    const double side = ex.params().view_side, seen = ex.params().footprint_side;
    ASSERT_LT(side + 0.1, seen - 0.1);
    const Pose2 beside(5.0, -(side + 0.1), 0.0); // the light 0.9 m to the left
    EXPECT_FALSE(ex.wantedLight(beside));
    ex.markSighted(0);
    EXPECT_EQ(ex.wantedLight(beside), 0u);
    EXPECT_FALSE(ex.wantedLight(Pose2(5.0, -(seen + 0.1), 0.0)));
    // Sighted is not used: it is still looked for, and a whole view fixes it.
    EXPECT_EQ(ex.wantedLight(Pose2(5.0, 0.0, 0.0)), 0u);
}

// The estimate's chart (which the heading gate measures the map's bend from): the mission's
// first record, then each record that fixes the pose, then a jump's target.
TEST(MissionExecutor, TheAnchorIsTheFirstRecordThenTheLastFixThenTheJumpsTarget) {
    Corridor c;
    c.map.lights.push_back({"l3", Pose2(10.0, 3.0, 0.0), 140, std::nullopt, std::nullopt});
    JumpStep jump;
    jump.from_light = "l2";
    jump.to_light = "l3";
    c.mission.steps.insert(
        c.mission.steps.begin(),
        SegmentStep{Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0), 0, {"l1", "l2"}});
    c.mission.steps[1] = jump;
    c.mission.steps.push_back(
        SegmentStep{Eigen::Vector2d(10, 3), Eigen::Vector2d(12, 3), std::nullopt, {"l3"}});
    MissionExecutor ex(c.mission, c.map);
    PoseEstimator est;
    EXPECT_FALSE(ex.anchor());
    start(ex, est);
    EXPECT_EQ(ex.anchor(), 0u);
    ex.markFixed(1);
    EXPECT_EQ(ex.anchor(), 1u);
    ex.markUsed(0); // dealt with, not fixed: the chart stays
    EXPECT_EQ(ex.anchor(), 1u);
    est.addOdometry(1.0, Pose2(10, 0, 0));
    ex.control(est); // arrives, jumps, starts the last segment
    EXPECT_EQ(ex.step(), 2u);
    EXPECT_EQ(ex.anchor(), 2u);
}

// A corridor whose map bends: the learning drive's heading drifted, so the tubes of two records
// 5 m apart point 0.4 rad off the line between them (grid at 2 %: 0.51 rad). Measured against
// its tube, the robot would steer the line 0.4 rad across the corridor and pass 2 m beside the
// next light; the segment measures both records along its line instead, and turns the estimate
// into that chart as the segment starts, so that the line ahead is the corridor.
TEST(MissionExecutor, AStraightSegmentMeasuresItsLandmarksAlongItsLine) {
    RobotMap map;
    for (int i = 0; i <= 100; ++i)
        map.trajectory.push_back({i * 0.25, Pose2(i * 0.05, 0.0, 0.0)});
    map.lights.push_back({"l1", Pose2(0.0, 0.0, 0.4), 0, std::nullopt, std::nullopt});
    map.lights.push_back({"l2", Pose2(5.0, 0.0, 0.4 - kPi), 100, std::nullopt, std::nullopt});
    Mission mission;
    mission.steps.push_back(
        SegmentStep{Eigen::Vector2d(0, 0), Eigen::Vector2d(5, 0), 0, {"l1", "l2"}});
    MissionExecutor ex(mission, map);
    PoseEstimator est;
    // Just fixed on l1: the estimate's heading is the corridor's as l1's tube gives it.
    est.addOdometry(0.0, Pose2(0, 0, 0.4));
    ex.control(est);
    ASSERT_TRUE(ex.straight());
    EXPECT_NEAR(ex.landmarkPose(0).theta, 0.0, 1e-12);
    EXPECT_NEAR(ex.landmarkPose(1).theta, -kPi, 1e-12); // the tube's half-turn kept
    EXPECT_EQ(ex.landmarkPose(1).t, map.lights[1].pose.t);
    EXPECT_NEAR(est.pose().theta, 0.0, 1e-12); // turned by -0.4 about the robot
    EXPECT_NEAR(est.pose().t.norm(), 0.0, 1e-12);
    ex.markFixed(0); // a fix on l1 is now measured along the line: nothing more to turn
    EXPECT_NEAR(ex.landmarkPose(0).theta, 0.0, 1e-12);
}

// Two records of crossing corridors (a corner between them): the line runs across both tubes,
// so the map's poses are kept and the estimate is not turned.
TEST(MissionExecutor, ASegmentRoundACornerKeepsTheMapsPoses) {
    RobotMap map;
    for (int i = 0; i <= 100; ++i)
        map.trajectory.push_back({i * 0.25, Pose2(i * 0.05, 0.0, 0.0)});
    map.lights.push_back({"l1", Pose2(0.0, 0.0, 0.0), 0, std::nullopt, std::nullopt});
    map.lights.push_back({"l2", Pose2(4.0, 4.0, 0.5 * kPi), 100, std::nullopt, std::nullopt});
    Mission mission;
    mission.steps.push_back(
        SegmentStep{Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 4), 0, {"l1", "l2"}});
    MissionExecutor ex(mission, map);
    PoseEstimator est;
    est.addOdometry(0.0, Pose2(0, 0, 0.0));
    ex.control(est);
    EXPECT_FALSE(ex.straight());
    EXPECT_EQ(ex.landmarkPose(1).theta, map.lights[1].pose.theta);
    EXPECT_NEAR(est.pose().theta, 0.0, 1e-12);
}
