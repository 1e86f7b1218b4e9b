#include "base/input_error.hpp"
#include "base/json_file.hpp"
#include "lights/robot_map_builder.hpp"
#include "sim/ceiling_camera.hpp"
#include "sim/diff_drive.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

using namespace waymark;

namespace {

// Drives 14 m straight under three lights with perfect odometry, marking a crossing under the
// second, and returns the learned map.
RobotMap learnStraightCorridor() {
    World w;
    w.lights = {
        {"L1", 2, 0, 0, 1.2, 0.15}, {"L2", 7, 0.1, 0.05, 1.2, 0.15}, {"L3", 12, 0, 0, 1.2, 0.15}};
    CeilingCamera cam({}, 1);
    RobotMapBuilder builder(cam.spec().intrinsics);
    DiffDriveRobot robot(RobotSpec{}, Pose2(), 1);
    builder.addOdometry(0, robot.odometryPose());
    bool marked = false;
    for (int i = 0; i < 700; ++i) {
        robot.step(0.4, 0.0, 0.05);
        builder.addOdometry(robot.time(), robot.odometryPose());
        if (i % 4 == 0)
            builder.addFrame(cam.render(w, robot.truePose()));
        if (!marked && robot.truePose().x() > 7.0)
            marked = builder.markCrossing("X");
    }
    return builder.finish();
}

} // namespace

TEST(RobotMapBuilder, RecordsEachLightOnceWithItsPoseAndRow) {
    const RobotMap map = learnStraightCorridor();
    ASSERT_EQ(map.lights.size(), 3u);
    const double xs[] = {2, 7, 12}, ys[] = {0, 0.1, 0}, ths[] = {0, 0.05, 0};
    for (int i = 0; i < 3; ++i) {
        const auto& l = map.lights[i];
        EXPECT_EQ(l.id, "l" + std::to_string(i + 1));
        EXPECT_NEAR(l.pose.x(), xs[i], 0.03) << l.id;
        EXPECT_NEAR(l.pose.y(), ys[i], 0.03) << l.id;
        EXPECT_NEAR(l.pose.theta, ths[i], 1.0 * kPi / 180) << l.id;
        ASSERT_LT(l.index, map.trajectory.size());
        // The light was seen from a pose near it (it was in view).
        EXPECT_LT((map.trajectory[l.index].pose.t - l.pose.t).norm(), 1.0);
    }
    EXPECT_FALSE(map.lights[0].crossing);
    EXPECT_EQ(map.lights[1].crossing, std::optional<std::string>("X"));
    EXPECT_NEAR(map.metres_per_pixel, 2.2 / 400, 2.2 / 400 * 0.01);
    EXPECT_TRUE(std::regex_match(map.map_id, std::regex("[0-9a-f]{64}")));
}

TEST(RobotMapIo, RoundTripKeepsContentAndId) {
    const RobotMap map = learnStraightCorridor();
    const auto dir = std::filesystem::temp_directory_path() / "waymark-robot-map-test";
    std::filesystem::create_directories(dir);
    const auto path = (dir / "map.json").string();
    saveRobotMap(map, path);
    const RobotMap back = loadRobotMap(path);
    EXPECT_EQ(back.map_id, map.map_id);
    EXPECT_EQ(back.lights.size(), map.lights.size());
    EXPECT_EQ(back.trajectory.size(), map.trajectory.size());
    EXPECT_EQ(back.lights[1].crossing, map.lights[1].crossing);
    EXPECT_NEAR(back.lights[2].pose.x(), map.lights[2].pose.x(), 1e-6);
    std::filesystem::remove_all(dir);
}

TEST(RobotMapIo, RejectsAnEditedMapAndBadRows) {
    const RobotMap map = learnStraightCorridor();
    nlohmann::ordered_json j = robotMapToJson(map);
    j["lights"][0]["x"] = 99.0;
    try {
        parseRobotMap(j, "m.json");
        FAIL() << "accepted an edited map";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "m.json: /map_id: does not match the content (file edited or damaged?)");
    }
    j = robotMapToJson(map);
    j["lights"][1]["index"] = 100000;
    try {
        parseRobotMap(j, "m.json");
        FAIL() << "accepted a bad index";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "m.json: /lights/1/index: must name a trajectory row (0.." +
                      std::to_string(map.trajectory.size() - 1) + "), got 100000");
    }
    j = robotMapToJson(map);
    j["trajectory"][3] = {1.0, 2.0};
    EXPECT_THROW(parseRobotMap(j, "m.json"), InputError);
}

// A map learned without any light cannot calibrate the camera: metres_per_pixel stays 0. It is
// still a map the tools must be able to save and read back.
// DISABLED: core bug. robotMapToJson always writes "metres_per_pixel" (0 when uncalibrated)
// but parseRobotMap reads it with optionalPositive, so its own output is refused:
// "m.json: /metres_per_pixel: must be > 0, got 0.0".
TEST(RobotMapIo, UncalibratedMapRoundTrips) {
    RobotMap map;
    for (int i = 0; i < 5; ++i)
        map.trajectory.push_back({i * 0.25, Pose2(i * 0.1, 0, 0)});
    map.map_id = computeMapId(map);
    ASSERT_EQ(map.metres_per_pixel, 0.0);
    const RobotMap back = parseRobotMap(robotMapToJson(map), "m.json");
    EXPECT_EQ(back.map_id, map.map_id);
    EXPECT_EQ(back.metres_per_pixel, 0.0);
}
