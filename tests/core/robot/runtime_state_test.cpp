// What a robot keeps across a restart (robot/runtime_state): each modality's map and its
// missions come back with the same ids and the same bytes; a damaged document is refused,
// naming the field.
#include "robot/runtime_state.hpp"

#include "base/input_error.hpp"
#include "base/json_file.hpp"
#include "base/sha256.hpp"
#include "lights/robot_map.hpp"
#include "markers/marker_map_edit.hpp"
#include "markers/marker_mission.hpp"
#include "robot/lights_modality.hpp"
#include "robot/markers_modality.hpp"
#include "robot/robot_runtime.hpp"
#include "robot/topo_modality.hpp"
#include "sim/corridor_topology.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_runtime_config.hpp"
#include "sim/sim_backend.hpp"
#include "sim/world.hpp"
#include "synthetic_marker_world.hpp"
#include "topo/topo_mission.hpp"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

std::unique_ptr<RobotRuntime> runtime() {
    static const Scenario s = loadScenario(
        WAYMARK_SOURCE_DIR "/tests/data/markers_scenarios/corridor-mini.scenario.json");
    return std::make_unique<RobotRuntime>(std::make_unique<SimBackend>(s, s.seed),
                                          runtimeConfigFor(s));
}

std::string upload(RobotRuntime& rt, const nlohmann::ordered_json& doc) {
    const std::string text = doc.dump();
    std::string id;
    const auto refused = rt.uploadMission(text, sha256Hex(text), id);
    EXPECT_FALSE(refused) << refused->message;
    return id;
}

// A lights mission of one segment from 1 m east of `p` to `p` on `map`.
nlohmann::ordered_json legTo(const RobotMap& map, const Eigen::Vector2d& p) {
    return {
        {"format", "waymark-mission"},
        {"version", 1},
        {"map_id", map.map_id},
        {"name", "leg"},
        {"steps", {{{"kind", "segment"}, {"from", {p.x() + 1, p.y()}}, {"to", {p.x(), p.y()}}}}}};
}

std::string missionText(const RobotRuntime& rt, const std::string& id) {
    std::string text;
    EXPECT_FALSE(rt.missionText(id, text));
    return text;
}

// Writes `from`'s state, reads it into a fresh runtime and checks that map.get and every
// mission.get answer the same bytes; returns the fresh runtime.
std::unique_ptr<RobotRuntime> restarted(const RobotRuntime& from) {
    const std::string saved = robotStateToJson(from).dump(2);
    auto rt = runtime();
    restoreRobotState(*rt, parseOrderedJsonText(saved, "state"), "state");
    EXPECT_EQ(rt->modality(), from.modality());
    EXPECT_EQ(rt->mapId(), from.mapId());
    EXPECT_EQ(rt->mapReply()->map.dump(), from.mapReply()->map.dump());
    EXPECT_EQ(rt->mapReply()->marker_map.dump(), from.mapReply()->marker_map.dump());
    EXPECT_EQ(rt->mapReply()->topo_map.dump(), from.mapReply()->topo_map.dump());
    EXPECT_EQ(rt->missionIds(), from.missionIds());
    for (const std::string& id : from.missionIds())
        EXPECT_EQ(missionText(*rt, id), missionText(from, id)) << id;
    EXPECT_EQ(robotStateToJson(*rt).dump(2), saved); // and it writes the same file again
    return rt;
}

std::string restoreError(const nlohmann::ordered_json& state) {
    auto rt = runtime();
    try {
        restoreRobotState(*rt, state, "robot-state.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

nlohmann::ordered_json lightsState() {
    auto rt = runtime();
    const RobotMap map = loadRobotMap(WAYMARK_SOURCE_DIR "/tests/data/golden/robot-map.json");
    rt->installMap<LightsModality>(map);
    upload(*rt, legTo(map, map.lights.front().pose.t));
    return robotStateToJson(*rt);
}

} // namespace

TEST(RobotState, ALightsMapAndItsMissionsComeBackByteForByte) {
    auto rt = runtime();
    const RobotMap map = loadRobotMap(WAYMARK_SOURCE_DIR "/tests/data/golden/robot-map.json");
    rt->installMap<LightsModality>(map);
    for (const Eigen::Vector2d& p : {map.lights.front().pose.t, map.lights.back().pose.t})
        upload(*rt, legTo(map, p));
    ASSERT_EQ(rt->missionIds(), (std::vector<std::string>{"m1", "m2"}));
    auto back = restarted(*rt);
    // The next upload is numbered after the restored ones.
    std::string id;
    const std::string text = missionText(*back, "m1");
    ASSERT_FALSE(back->uploadMission(text, sha256Hex(text), id));
    EXPECT_EQ(id, "m3");
}

TEST(RobotState, AMarkerMapAndItsMissionComeBack) {
    auto rt = runtime();
    MarkerMap map;
    for (const auto& [name, pose] : waymark::testing::corridorPoints())
        addLocalMap(map, waymark::testing::localMapFromWorld(name, pose,
                                                             waymark::testing::corridorCodes()));
    rt->installMap<MarkersModality>(map);
    upload(*rt, markerMissionToJson(MarkerMission{"to the end", map.global_maps.front().id,
                                                  Eigen::Vector2d(2.0, 0.5)}));
    restarted(*rt);
}

TEST(RobotState, ATopologicalMapComesBackWithItsId) {
    auto rt = runtime();
    const World world = loadWorld(WAYMARK_SOURCE_DIR "/resources/worlds/topo-loop.world.json");
    rt->installMap<TopoModality>(corridorTopology(world).asMap(), std::string("topo-1234"));
    upload(*rt, topoMissionToJson(TopoMission{"topo-1234", std::nullopt}));
    auto back = restarted(*rt);
    EXPECT_EQ(back->mapId(), "topo-1234");
}

TEST(RobotState, WhileAnotherModalityLearnsTheCurrentMapIsKept) {
    // The robot holds a lights map and learns markers: a lights mission accepted now is kept
    // with the lights map it belongs to, not under the modality being learned.
    auto rt = runtime();
    const RobotMap map = loadRobotMap(WAYMARK_SOURCE_DIR "/tests/data/golden/robot-map.json");
    rt->installMap<LightsModality>(map);
    ASSERT_FALSE(rt->startLearning("markers"));
    ASSERT_EQ(rt->modality(), "markers");
    upload(*rt, legTo(map, map.lights.front().pose.t));
    const auto state = robotStateToJson(*rt);
    EXPECT_EQ(state["modality"], "lights");
    auto back = runtime();
    restoreRobotState(*back, state, "state");
    EXPECT_EQ(back->mapId(), map.map_id);
    EXPECT_EQ(back->missionIds(), (std::vector<std::string>{"m1"}));
}

TEST(RobotState, NoMapIsKeptAsNoMap) {
    auto rt = runtime();
    const auto state = robotStateToJson(*rt);
    EXPECT_TRUE(state["map"].is_null());
    auto back = runtime();
    restoreRobotState(*back, state, "state");
    EXPECT_FALSE(back->mapReply());
}

TEST(RobotState, ADamagedDocumentIsRefusedNamingTheField) {
    auto state = lightsState();
    EXPECT_EQ(restoreError(nlohmann::ordered_json::object()),
              "robot-state.json: /format: missing required field");
    auto s = state;
    s["modality"] = "sonar";
    EXPECT_EQ(restoreError(s), "robot-state.json: /modality: no modality named \"sonar\"");
    s = state;
    s["modality"] = "markers"; // the map is a lights map
    EXPECT_EQ(restoreError(s), "robot-state.json: /map/map: not a marker map (markers)");
    s = state;
    s["map"]["map"]["lights"] = 3;
    EXPECT_NE(restoreError(s).find("robot-state.json: /map/map/lights"), std::string::npos)
        << restoreError(s);
    s = state;
    s["missions"][0]["id"] = "first";
    EXPECT_EQ(restoreError(s), "robot-state.json: /missions/0: mission id \"first\" is not m<N>");
    s = state;
    s["missions"][0]["mission"]["map_id"] = "another";
    EXPECT_NE(restoreError(s).find("robot-state.json: /missions/0: mission m1: "),
              std::string::npos)
        << restoreError(s);
    s = state;
    s["missions"].push_back(s["missions"][0]);
    EXPECT_EQ(restoreError(s), "robot-state.json: /missions/1: mission m1 is stored twice");
    s = state;
    s["mision"] = 1;
    EXPECT_EQ(restoreError(s), "robot-state.json: /mision: unknown key");
    s = state;
    s["next_mission"] = 0;
    EXPECT_EQ(restoreError(s), "robot-state.json: /next_mission: expected an integer >= 1");
}
