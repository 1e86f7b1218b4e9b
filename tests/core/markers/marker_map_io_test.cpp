#include "markers/marker_map_edit.hpp"
#include "markers/marker_map_io.hpp"
#include "synthetic_marker_world.hpp"

#include "base/input_error.hpp"
#include "base/json_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

using namespace waymark;
using namespace waymark::testing;

namespace {

MarkerMap sampleMap() {
    MarkerMap map;
    for (const auto& [name, pose] : corridorPoints())
        addLocalMap(map, localMapFromWorld(name, pose, corridorCodes()));
    // A separate room: a second global map.
    addLocalMap(map, localMapFromWorld("Kitchen", Pose2(20, 0, 0),
                                       {{"K1", Pose2(21, 1, -kPi / 2), 0.6, 0.1}}));
    map.local_maps[0].codes[0].corner_sd_px = 0.4321;
    addAnnotation(map, 0, "say hello", {2.0, 0.3});
    return map;
}

std::string parseError(const std::string& text) {
    try {
        parseMarkerMap(parseOrderedJsonText(text, "m.json"), "m.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

} // namespace

TEST(MarkerMapIo, RoundTripThroughAFile) {
    const MarkerMap map = sampleMap();
    ASSERT_EQ(map.global_maps.size(), 2u);
    const auto dir = std::filesystem::temp_directory_path() /
                     ("waymark-marker-map-io-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "markers.json").string();
    saveMarkerMap(map, path);
    const MarkerMap back = loadMarkerMap(path);
    EXPECT_EQ(markerMapToJson(back), markerMapToJson(map));
    ASSERT_EQ(back.local_maps.size(), map.local_maps.size());
    EXPECT_EQ(back.local_maps[0].codes[0].corner_sd_px, 0.4321);
    EXPECT_EQ(back.global_maps[0].annotations.size(), 1u);
    EXPECT_EQ(back.global_maps[1].codes.at("K1").size_m, 0.1);
    // No temporary left beside it.
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir))
        ++files;
    EXPECT_EQ(files, 1);
    std::filesystem::remove_all(dir);
}

// Without "global_maps" the reader assembles them from the local maps.
TEST(MarkerMapIo, GlobalMapsAssembledWhenAbsent) {
    nlohmann::ordered_json j = markerMapToJson(sampleMap());
    j.erase("global_maps");
    const MarkerMap back = parseMarkerMap(j, "m.json");
    const MarkerMap orig = sampleMap();
    ASSERT_EQ(back.global_maps.size(), orig.global_maps.size());
    for (size_t k = 0; k < orig.global_maps.size(); ++k) {
        EXPECT_EQ(back.global_maps[k].links, orig.global_maps[k].links);
        for (const auto& [name, pose] : orig.global_maps[k].observation_points)
            EXPECT_NEAR((back.global_maps[k].observation_points.at(name).t - pose.t).norm(), 0,
                        1e-5);
    }
}

// A point joined by dead reckoning keeps its walked pose, and its global map says which join
// was walked.
TEST(MarkerMapIo, WalkedPosesAndWalkedJoinsRoundTrip) {
    MarkerMap map;
    addLocalMap(map,
                localMapFromWorld("hall", Pose2(0.5, 0, 0), {{"H1", Pose2(1.0, 1.0, -kPi / 2)}}));
    LocalMap room =
        localMapFromWorld("room", Pose2(1.5, -1.0, -kPi / 2), {{"R1", Pose2(2.0, -2.0, kPi / 2)}});
    room.walked_from = "hall";
    room.walked_pose = Pose2(1.0, -1.0, -kPi / 2);
    addLocalMap(map, room);
    ASSERT_EQ(map.global_maps.size(), 1u);
    const auto j = markerMapToJson(map);
    EXPECT_EQ(j["local_maps"][1]["walked_pose"]["x"], 1.0);
    EXPECT_EQ(j["global_maps"][0]["joins"][0]["walked"], true);
    EXPECT_FALSE(j["global_maps"][0]["joins"][0].contains("code"));
    const MarkerMap back = parseMarkerMap(j, "m.json");
    ASSERT_TRUE(back.local_maps[1].walked_pose);
    EXPECT_NEAR(back.local_maps[1].walked_pose->theta, -kPi / 2, 1e-6);
    ASSERT_EQ(back.global_maps[0].joins.size(), 1u);
    EXPECT_TRUE(back.global_maps[0].joins[0].walked);
    EXPECT_EQ(markerMapToJson(back), j);
    EXPECT_EQ(parseError(R"({"format": "waymark-marker-map", "version": 1, "local_maps": [
        {"observation_point": "P1", "codes": [],
         "walked_pose": {"x": 1, "y": 0, "theta": 0}}]})"),
              "m.json: /local_maps/0/walked_pose: a walked pose needs walked_from (the point it "
              "is relative to)");
}

TEST(MarkerMapIo, MalformedFilesNameTheField) {
    EXPECT_EQ(parseError(R"({"format": "waymark-marker-map", "version": 1, "local_maps": [
        {"observation_point": "P1", "codes": [
            {"label": "A01", "x": 1, "y": 0, "yaw": 3.1},
            {"label": "A02", "x": "far", "y": 0, "yaw": 3.1}]}]})"),
              "m.json: /local_maps/0/codes/1/x: expected a number, got string");
    EXPECT_EQ(parseError(R"({"format": "waymark-marker-map", "version": 1, "local_maps": [
        {"observation_point": "P1", "codes": []},
        {"observation_point": "P1", "codes": []}]})"),
              "m.json: /local_maps/1/observation_point: duplicate observation point \"P1\"");
    EXPECT_EQ(parseError(R"({"format": "waymark-marker-map", "version": 1, "local_maps": [
        {"observation_point": "P1", "codes": []}], "global_maps": [
        {"id": 0, "observation_points": [{"name": "P1", "x": 0, "y": 0, "theta": 0}],
         "codes": [], "links": [["P1", "P9"]]}]})"),
              "m.json: /global_maps/0/links/0/1: unknown observation point \"P9\" (no local map "
              "has it)");
    const std::string version =
        parseError(R"({"format": "waymark-marker-map", "version": 2, "local_maps": []})");
    EXPECT_NE(version.find("/version"), std::string::npos) << version;
    const std::string typo = parseError(R"({"format": "waymark-marker-map", "version": 1,
        "local_maps": [{"observation_point": "P1", "codez": []}]})");
    EXPECT_NE(typo.find("/local_maps/0/codez: unknown field"), std::string::npos) << typo;
    // A positive size that the writer's micrometre rounding would turn into 0 (found by fuzzing).
    EXPECT_EQ(parseError(R"({"format": "waymark-marker-map", "version": 1, "local_maps": [
        {"observation_point": "P1", "codes": [
            {"label": "A01", "x": 1, "y": 0, "yaw": 3.1, "size": 8e-52}]}]})"),
              "m.json: /local_maps/0/codes/0/size: a code is at least 0.001 m wide, got 8e-52");
    EXPECT_EQ(parseError(R"({"format": "waymark-marker-map", "version": 1, "local_maps": [
        {"observation_point": "P1", "codes": [
            {"label": "A01", "x": 1, "y": 0, "yaw": 3.1, "samples": 3333733333}]}]})"),
              "m.json: /local_maps/0/codes/0/samples: expected an integer from 0 to 2147483647, "
              "got 3333733333");
}
