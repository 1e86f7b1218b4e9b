// Obstacles standing in corridors: told from front walls and doors, cut out of the features, and
// driven around by the corridor driver.
#include "depth_scene.hpp"
#include "geometry/angles.hpp"
#include "topo/corridor_driver.hpp"
#include "topo/corridor_features.hpp"
#include "topo/obstacle_detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace waymark;
using namespace waymark::test;

namespace {

// A straight corridor along +x, walls at y = +-halfWidth, from x = -10 to 40.
std::vector<WallSegment> corridor(double halfWidth = 1.0) {
    return {{{-10, halfWidth}, {40, halfWidth}}, {{-10, -halfWidth}, {40, -halfWidth}}};
}

// Adds an axis-aligned box [x0, x1] x [y0, y1].
void addBox(std::vector<WallSegment>& walls, double x0, double x1, double y0, double y1) {
    const Eigen::Vector2d p[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    for (int i = 0; i < 4; ++i)
        walls.push_back({p[i], p[(i + 1) % 4]});
}

// Distance from p to the box's outline (0 inside).
double boxDistance(const Eigen::Vector2d& p, double x0, double x1, double y0, double y1) {
    const double dx = std::max({x0 - p.x(), 0.0, p.x() - x1});
    const double dy = std::max({y0 - p.y(), 0.0, p.y() - y1});
    return std::hypot(dx, dy);
}

} // namespace

TEST(Obstacle, BoxAheadIsFoundWithItsExtentAndCutOutOfTheFeatures) {
    auto walls = corridor();
    addBox(walls, 4.0, 4.6, 0.2, 0.8); // on the left half
    const DepthFrame frame = renderDepthFrame(walls, Pose2(0, 0, 0));

    const CorridorObservation o = observeCorridor(frame);
    ASSERT_TRUE(o.obstacle);
    EXPECT_NEAR(o.obstacle->distance, 4.0, 0.05);
    EXPECT_NEAR(o.obstacle->left, 0.8, 0.05);
    EXPECT_NEAR(o.obstacle->right, 0.2, 0.05);
    EXPECT_TRUE(o.obstacle->passable);
    EXPECT_NEAR(o.obstacle->pass_lateral, -0.4, 0.05); // the middle of the right-hand gap
    // What is left is a corridor going on: no front wall, no outlet.
    EXPECT_FALSE(o.front_distance);
    EXPECT_NE(o.features[1], 0);
    EXPECT_NE(o.features[0], 1);
    EXPECT_NE(o.features[2], 1);

    // Without the cut the box is the front wall the corridor ends at.
    const DepthCurve curve = extractDepthCurve(frame);
    const CorridorObservation raw = extractFeatures(curve, segmentCurve(curve));
    ASSERT_TRUE(raw.front_distance);
    EXPECT_NEAR(*raw.front_distance, 4.0, 0.1);
}

TEST(Obstacle, FrontWallsOfEveryTypeAndDoorsAreNone) {
    for (CorridorType y = 0; y < 8; ++y) {
        const CorridorObservation o = observeCorridor(
            renderDepthFrame(junctionLayout(y, 3.0), Pose2(y == 0 ? 0.5 : 0.0, 0, 0)));
        EXPECT_FALSE(o.obstacle) << corridorTypeName(y) << " at " << o.obstacle->distance;
    }
    for (const bool left : {true, false}) {
        const CorridorObservation o =
            observeCorridor(renderDepthFrame(doorRecessLayout(3.0, left), Pose2(0, 0, 0)));
        EXPECT_FALSE(o.obstacle) << (left ? "left" : "right") << " door";
    }
}

TEST(Obstacle, BoxLeavingNoRoomIsAWall) {
    auto walls = corridor();
    addBox(walls, 3.0, 3.5, -0.5, 0.8); // gaps of 0.5 and 0.2 m: the robot needs 0.8
    const CorridorObservation o = observeCorridor(renderDepthFrame(walls, Pose2(0, 0, 0)));
    if (o.obstacle)
        EXPECT_FALSE(o.obstacle->passable);
    ASSERT_TRUE(o.front_distance);
    EXPECT_NEAR(*o.front_distance, 3.0, 0.1);
}

TEST(Obstacle, OneWallIsEnoughOnlyWithTheCorridorWidthKnown) {
    auto walls = corridor();
    addBox(walls, 4.0, 4.6, 0.2, 0.8);
    const DepthCurve curve = extractDepthCurve(renderDepthFrame(walls, Pose2(0, 0, 0)));
    CorridorObservation oneWall; // as when the object hides the left wall
    oneWall.heading_error = 0.0;
    oneWall.half_width = 1.0;
    oneWall.right_wall = 1.0;
    EXPECT_FALSE(findObstacle(curve, oneWall));
    CorridorObservation known = oneWall; // as extractFeatures places it with the width known
    placeWithKnownWidth(known, 1.0);
    const auto o = findObstacle(curve, known);
    ASSERT_TRUE(o);
    EXPECT_NEAR(o->camera_lateral, 0.0, 1e-9);
    EXPECT_NEAR(o->left, 0.8, 0.05);
}

TEST(Obstacle, MaskingTakesTheFilledNeighboursToo) {
    DepthCurve c;
    c.x.assign(10, 1.0);
    c.z.assign(10, 2.0);
    c.valid.assign(10, 1);
    c.measured = {1, 1, 0, 1, 1, 1, 0, 0, 1, 1};
    maskColumns(c, 3, 5);
    const std::vector<char> valid{1, 1, 0, 0, 0, 0, 0, 0, 1, 1};
    EXPECT_EQ(c.valid, valid);
    EXPECT_EQ(c.z[4], 0.0);
}

// Closed loop: the driver, the camera and perfect kinematics in a corridor with a box.
TEST(Obstacle, DriverGoesAroundTheBoxAndBackToTheCentre) {
    for (const double side : {1.0, -1.0}) { // the box on the left, then on the right
        auto walls = corridor(1.1);
        const double y0 = side > 0 ? 0.1 : -0.7, y1 = y0 + 0.6;
        addBox(walls, 8.0, 8.6, y0, y1);
        CorridorDriverParams params;
        CorridorDriver driver(params);
        Pose2 pose(0, 0, 0);
        driver.start(pose);
        double nearest = 1e9, beside = 0.0;
        bool avoided = false;
        const double dt = 0.05;
        for (int i = 0; i < 900 && pose.t.x() < 16.0; ++i) {
            CorridorObservation seen;
            const bool frame = i % 4 == 0; // 5 Hz
            if (frame)
                seen = observeCorridor(renderDepthFrame(walls, pose));
            const auto [v, w] = driver.step(pose, frame ? &seen : nullptr);
            ASSERT_FALSE(driver.waiting()) << "stopped as at a junction at x " << pose.t.x();
            avoided = avoided || driver.avoiding();
            pose.theta = wrapAngle(pose.theta + w * dt);
            pose.t += v * dt * Eigen::Vector2d(std::cos(pose.theta), std::sin(pose.theta));
            nearest = std::min(nearest, boxDistance(pose.t, 8.0, 8.6, y0, y1));
            if (pose.t.x() > 8.0 && pose.t.x() < 8.6)
                beside = pose.t.y();
        }
        EXPECT_TRUE(avoided);
        EXPECT_GE(pose.t.x(), 16.0) << "did not get past the box";
        EXPECT_GT(nearest, 0.4) << "side " << side; // body radius 0.25 and a margin
        EXPECT_LT(side * beside, 0.0) << "passed on the box's side";
        EXPECT_LT(std::abs(pose.t.y()), 0.15) << "not back on the centre line";
        EXPECT_LT(std::abs(beside), 1.1 - 0.3) << "too close to the wall";
    }
}
