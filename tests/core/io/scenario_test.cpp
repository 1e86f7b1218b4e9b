#include "base/input_error.hpp"
#include "base/json_file.hpp"
#include "sim/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>

namespace waymark {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// The world of every scenario test: the L A(0,0) - B(20,0) - C(20,12) plus an isolated node D.
const char* const kWorld = R"({
  "format": "waymark-world", "version": 1, "name": "L",
  "corridors": { "width": 2.4,
                 "nodes": { "A": [0, 0], "B": [20, 0], "C": [20, 12], "D": [50, 50] },
                 "edges": [["A", "B"], ["B", "C"]] } })";

const char* const kScenario = R"({
  "format": "waymark-scenario", "version": 1, "name": "base",
  "world": "w.world.json",
  "modality": "lights", "seed": 7,
  "robot": { "wheel_base": 0.5, "speed": 0.3,
             "odometry": { "left_scale": 1.003, "right_scale": 0.997, "noise": 0.01 } },
  "learn": { "tour": ["A", "B", "C", "B", "A"], "mark_crossings": false },
  "routes": [ { "name": "back", "via": ["C", "B", { "node": "A", "toward": "B", "distance": 3.0 }] },
              { "name": "far", "via": ["A", "C"] } ] })";

// A directory holding the world file "w.world.json", removed afterwards.
class ScenarioDir {
  public:
    explicit ScenarioDir(const std::string& tag)
        : dir_(fs::temp_directory_path() /
               ("waymark_scenario_test_" + std::to_string(::getpid()) + "_" + tag)) {
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        write("w.world.json", kWorld);
    }
    ~ScenarioDir() { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    void write(const std::string& name, const std::string& text) const {
        std::ofstream(path(name), std::ios::binary) << text;
    }

  private:
    fs::path dir_;
};

TEST(ScenarioTest, LoadsEveryField) {
    const ScenarioDir dir("full");
    dir.write("s.json", kScenario);
    const Scenario s = loadScenario(dir.path("s.json"));
    EXPECT_EQ(s.name, "base");
    EXPECT_EQ(s.source, dir.path("s.json"));
    EXPECT_EQ(s.world_path, "w.world.json");
    EXPECT_EQ(s.world.name, "L");
    EXPECT_EQ(s.world.node_order, (std::vector<std::string>{"A", "B", "C", "D"}));
    EXPECT_EQ(s.modality, "lights");
    EXPECT_EQ(s.seed, 7u);
    EXPECT_DOUBLE_EQ(s.robot.wheel_base, 0.5);
    EXPECT_DOUBLE_EQ(s.robot.speed, 0.3);
    EXPECT_DOUBLE_EQ(s.robot.odometry.left_scale, 1.003);
    EXPECT_DOUBLE_EQ(s.robot.odometry.right_scale, 0.997);
    EXPECT_DOUBLE_EQ(s.robot.odometry.noise, 0.01);
    EXPECT_EQ(s.learn.tour, (std::vector<std::string>{"A", "B", "C", "B", "A"}));
    EXPECT_FALSE(s.learn.mark_crossings);
    ASSERT_EQ(s.routes.size(), 2u);
    EXPECT_EQ(s.routes[0].name, "back");
    ASSERT_EQ(s.routes[0].via.size(), 3u);
    EXPECT_EQ(s.routes[0].via[0].node, "C");
    EXPECT_FALSE(s.routes[0].via[0].isPoint());
    EXPECT_TRUE(s.routes[0].via[2].isPoint());
    EXPECT_EQ(s.routes[0].via[2].node, "A");
    EXPECT_EQ(s.routes[0].via[2].toward, "B");
    EXPECT_DOUBLE_EQ(s.routes[0].via[2].distance, 3.0);
    // Consecutive via nodes need not share an edge, only be connected.
    EXPECT_EQ(s.routes[1].via[1].node, "C");
}

TEST(ScenarioTest, LoadsFaults) {
    const ScenarioDir dir("faults");
    Json j = Json::parse(kScenario);
    j["faults"] = {{"lights_off", {"N:B", "E:A-B:2"}}, {"lights_off_fraction", 0.25}};
    writeJsonFileAtomic(dir.path("s.json"), j);
    const Scenario s = loadScenario(dir.path("s.json"));
    EXPECT_EQ(s.faults.lights_off, (std::vector<std::string>{"N:B", "E:A-B:2"}));
    EXPECT_DOUBLE_EQ(s.faults.lights_off_fraction, 0.25);
    writeJsonFileAtomic(dir.path("none.json"), Json::parse(kScenario));
    const Scenario none = loadScenario(dir.path("none.json"));
    EXPECT_TRUE(none.faults.lights_off.empty());
    EXPECT_EQ(none.faults.lights_off_fraction, 0.0);
}

TEST(ScenarioTest, DefaultsAndInlineWorld) {
    Json j = Json::parse(R"({ "format": "waymark-scenario", "version": 1, "name": "min",
                               "learn": { "tour": ["C", "A"] } })");
    j["world"] = Json::parse(kWorld);
    const Scenario s = parseScenario(j, "inline.json", "/nonexistent");
    EXPECT_TRUE(s.world_path.empty());
    EXPECT_EQ(s.world.node_order, (std::vector<std::string>{"A", "B", "C", "D"}));
    EXPECT_EQ(s.modality, "lights");
    EXPECT_EQ(s.seed, 1u);
    EXPECT_DOUBLE_EQ(s.robot.wheel_base, RobotSpec{}.wheel_base);
    EXPECT_DOUBLE_EQ(s.robot.speed, RobotSpec{}.speed);
    EXPECT_DOUBLE_EQ(s.robot.odometry.left_scale, 1.0);
    EXPECT_DOUBLE_EQ(s.robot.odometry.noise, 0.0);
    EXPECT_TRUE(s.learn.mark_crossings);
    EXPECT_TRUE(s.routes.empty());
    EXPECT_TRUE(s.world.lights_automatic);
}

TEST(ScenarioTest, WorldPathIsRelativeToTheScenarioFile) {
    const ScenarioDir dir("relative");
    fs::create_directories(dir.path("sub/worlds"));
    dir.write("sub/worlds/x.world.json", kWorld);
    Json j = Json::parse(kScenario);
    j["world"] = "worlds/x.world.json";
    dir.write("sub/s.json", j.dump());
    EXPECT_EQ(loadScenario(dir.path("sub/s.json")).world.name, "L");
}

// The topo modality is not implemented yet: its fields stay open (markers and lights are
// strict; see markers_scenario_test for the markers fields).
TEST(ScenarioTest, TopoScenarioFieldsAreChecked) {
    const ScenarioDir dir("topo");
    Json j = Json::parse(kScenario);
    j["modality"] = "topo";
    j.erase("learn");
    j.erase("routes");
    const auto message = [&](const Json& doc) {
        dir.write("s.json", doc.dump());
        try {
            loadScenario(dir.path("s.json"));
        } catch (const InputError& e) {
            return std::string(e.what()).substr(dir.path("s.json").size() + 2);
        }
        return std::string("no error");
    };
    EXPECT_EQ(message(j), "/explore: missing required field");
    Json ok = j;
    const std::string a = "A", b = "B"; // joined in w.world.json
    ok["explore"] = {{"start", a}, {"toward", b}};
    ok["robot"]["depth"] = {{"max_range", 6.0}};
    dir.write("s.json", ok.dump());
    const Scenario s = loadScenario(dir.path("s.json"));
    ASSERT_TRUE(s.topo);
    EXPECT_EQ(s.topo->depth.max_range, 6.0);
    EXPECT_EQ(s.topo->explore.start, a);
    EXPECT_EQ(s.topo->max_distance_m, 800.0);
    Json bad = ok;
    bad["robot"]["depth"]["zoom"] = 2;
    EXPECT_EQ(message(bad).substr(0, 27), "/robot/depth/zoom: unknown ");
    bad = ok;
    bad["explore"]["toward"] = a;
    EXPECT_EQ(message(bad), "/explore/toward: no corridor joins \"" + a + "\" and \"" + a + "\"");
    bad = ok;
    bad["explore"]["policy"] = "greedy";
    EXPECT_EQ(message(bad), "/explore/policy: unknown policy \"greedy\" (expected: random)");
}

TEST(ScenarioTest, ErrorsInTheWorldFileNameTheWorldFile) {
    const std::string data = WAYMARK_TEST_DATA_DIR;
    try {
        loadScenario(data + "/bad/bad_world.scenario.json");
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_EQ(e.source(), data + "/bad/unknown_node.world.json");
        EXPECT_EQ(std::string(e.what()),
                  data + "/bad/unknown_node.world.json: /corridors/edges/1/1: unknown node \"D\"");
    }
}

TEST(ScenarioTest, ShippedScenariosLoad) {
    const fs::path dir = fs::path(WAYMARK_SOURCE_DIR) / "resources" / "scenarios";
    int count = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".json")
            continue;
        SCOPED_TRACE(e.path().string());
        EXPECT_NO_THROW(loadScenario(e.path().string()));
        ++count;
    }
    EXPECT_GT(count, 0);
}

// --- Bad input: every malformed field has its own message. "{src}" stands for the scenario
// file and "{dir}" for its directory.

struct BadScenario {
    const char* name;
    const char* patch; // RFC 6902 patch applied to kScenario, or nullptr
    const char* raw;   // the whole file instead, or nullptr (both null: no file)
    const char* expected;
};

const BadScenario kBadScenarios[] = {
    {"MissingFile", nullptr, nullptr, "{src}: cannot open file: No such file or directory"},
    {"SyntaxError", nullptr, "{ \"format\": \"waymark-scenario\"\n  \"version\": 1 }",
     "{src}: 2:11: syntax error while parsing object - unexpected string literal; expected '}'"},
    {"WrongFormat", R"([{"op": "replace", "path": "/format", "value": "waymark-world"}])", nullptr,
     "{src}: /format: expected \"waymark-scenario\", got \"waymark-world\""},
    {"UnknownVersion", R"([{"op": "replace", "path": "/version", "value": 0}])", nullptr,
     "{src}: /version: unsupported version 0 (this reader supports version 1)"},
    {"UnknownTopLevelField", R"([{"op": "add", "path": "/robots", "value": {}}])", nullptr,
     "{src}: /robots: unknown field (allowed: format, version, name, world, modality, seed, "
     "robot, learn, routes, faults)"},
    {"MissingName", R"([{"op": "remove", "path": "/name"}])", nullptr,
     "{src}: /name: missing required field"},
    {"MissingWorld", R"([{"op": "remove", "path": "/world"}])", nullptr,
     "{src}: /world: missing required field"},
    {"WorldNumber", R"([{"op": "replace", "path": "/world", "value": 3}])", nullptr,
     "{src}: /world: expected a world file name (string) or a world object, got number"},
    {"WorldEmptyPath", R"([{"op": "replace", "path": "/world", "value": ""}])", nullptr,
     "{src}: /world: must not be empty"},
    {"WorldFileMissing", R"([{"op": "replace", "path": "/world", "value": "nope.world.json"}])",
     nullptr, "{dir}/nope.world.json: cannot open file: No such file or directory"},
    {"InlineWorldBadWidth", R"([{"op": "replace", "path": "/world", "value":
        {"format": "waymark-world", "version": 1, "name": "i",
         "corridors": {"width": -1, "nodes": {"A": [0, 0]}, "edges": []}}}])",
     nullptr, "{src}: /world/corridors/width: must be > 0, got -1"},
    {"InlineWorldWrongFormat", R"([{"op": "replace", "path": "/world", "value": {"format": "x"}}])",
     nullptr, "{src}: /world/format: expected \"waymark-world\", got \"x\""},
    {"UnknownModality", R"([{"op": "replace", "path": "/modality", "value": "sonar"}])", nullptr,
     "{src}: /modality: unknown modality \"sonar\" (expected one of: lights, markers, topo)"},
    {"ModalityNumber", R"([{"op": "replace", "path": "/modality", "value": 3}])", nullptr,
     "{src}: /modality: expected a string, got number"},
    {"NegativeSeed", R"([{"op": "replace", "path": "/seed", "value": -1}])", nullptr,
     "{src}: /seed: must be >= 0, got -1"},
    {"FractionalSeed", R"([{"op": "replace", "path": "/seed", "value": 1.5}])", nullptr,
     "{src}: /seed: expected an integer, got 1.5"},
    {"SeedString", R"([{"op": "replace", "path": "/seed", "value": "7"}])", nullptr,
     "{src}: /seed: expected an integer, got string"},
    {"SeedTooLarge", R"([{"op": "replace", "path": "/seed", "value": 4294967296}])", nullptr,
     "{src}: /seed: must be <= 4294967295, got 4294967296"},
    {"RobotNotObject", R"([{"op": "replace", "path": "/robot", "value": []}])", nullptr,
     "{src}: /robot: expected an object, got array"},
    {"ZeroWheelBase", R"([{"op": "replace", "path": "/robot/wheel_base", "value": 0}])", nullptr,
     "{src}: /robot/wheel_base: must be > 0, got 0"},
    {"NegativeSpeed", R"([{"op": "replace", "path": "/robot/speed", "value": -0.4}])", nullptr,
     "{src}: /robot/speed: must be > 0, got -0.4"},
    {"RobotUnknownField", R"([{"op": "add", "path": "/robot/mass", "value": 20}])", nullptr,
     "{src}: /robot/mass: unknown field (allowed: wheel_base, speed, odometry)"},
    {"ZeroLeftScale", R"([{"op": "replace", "path": "/robot/odometry/left_scale", "value": 0}])",
     nullptr, "{src}: /robot/odometry/left_scale: must be > 0, got 0"},
    {"NegativeRightScale",
     R"([{"op": "replace", "path": "/robot/odometry/right_scale", "value": -1}])", nullptr,
     "{src}: /robot/odometry/right_scale: must be > 0, got -1"},
    {"NegativeNoise", R"([{"op": "replace", "path": "/robot/odometry/noise", "value": -0.01}])",
     nullptr, "{src}: /robot/odometry/noise: must be >= 0, got -0.01"},
    {"OdometryUnknownField", R"([{"op": "add", "path": "/robot/odometry/bias", "value": 0}])",
     nullptr,
     "{src}: /robot/odometry/bias: unknown field (allowed: left_scale, right_scale, "
     "noise)"},
    {"MissingLearn", R"([{"op": "remove", "path": "/learn"}])", nullptr,
     "{src}: /learn: missing required field"},
    {"MissingTour", R"([{"op": "remove", "path": "/learn/tour"}])", nullptr,
     "{src}: /learn/tour: missing required field"},
    {"TourTooShort", R"([{"op": "replace", "path": "/learn/tour", "value": ["A"]}])", nullptr,
     "{src}: /learn/tour: needs at least 2 nodes, got 1"},
    {"TourUnknownNode", R"([{"op": "replace", "path": "/learn/tour/2", "value": "X"}])", nullptr,
     "{src}: /learn/tour/2: unknown node \"X\""},
    {"TourItemNumber", R"([{"op": "replace", "path": "/learn/tour/1", "value": 5}])", nullptr,
     "{src}: /learn/tour/1: expected a string, got number"},
    {"TourRepeatsNode", R"([{"op": "replace", "path": "/learn/tour/3", "value": "C"}])", nullptr,
     "{src}: /learn/tour/3: same node as the previous item (\"C\")"},
    {"TourUnreachableNode", R"([{"op": "replace", "path": "/learn/tour/3", "value": "D"}])",
     nullptr, "{src}: /learn/tour/3: node \"D\" is not reachable from \"C\" through corridors"},
    {"MarkCrossingsString",
     R"([{"op": "replace", "path": "/learn/mark_crossings", "value": "yes"}])", nullptr,
     "{src}: /learn/mark_crossings: expected a boolean, got string"},
    {"LearnUnknownField", R"([{"op": "add", "path": "/learn/laps", "value": 2}])", nullptr,
     "{src}: /learn/laps: unknown field (allowed: tour, mark_crossings)"},
    {"RoutesObject", R"([{"op": "replace", "path": "/routes", "value": {}}])", nullptr,
     "{src}: /routes: expected an array, got object"},
    {"RouteMissingName", R"([{"op": "remove", "path": "/routes/1/name"}])", nullptr,
     "{src}: /routes/1/name: missing required field"},
    {"DuplicateRouteName", R"([{"op": "replace", "path": "/routes/1/name", "value": "back"}])",
     nullptr,
     "{src}: /routes/1/name: duplicate route name \"back\" (first used at "
     "/routes/0/name)"},
    {"RouteUnknownField", R"([{"op": "add", "path": "/routes/0/speed", "value": 1}])", nullptr,
     "{src}: /routes/0/speed: unknown field (allowed: name, via)"},
    {"ViaTooShort", R"([{"op": "replace", "path": "/routes/1/via", "value": ["A"]}])", nullptr,
     "{src}: /routes/1/via: needs at least 2 items, got 1"},
    {"ViaItemNumber", R"([{"op": "replace", "path": "/routes/1/via/0", "value": 1}])", nullptr,
     "{src}: /routes/1/via/0: expected a node name or an object {node, toward, distance}, got "
     "number"},
    {"ViaUnknownNode", R"([{"op": "replace", "path": "/routes/0/via/1", "value": "Q"}])", nullptr,
     "{src}: /routes/0/via/1: unknown node \"Q\""},
    {"ViaRepeatsNode", R"([{"op": "replace", "path": "/routes/0/via/1", "value": "C"}])", nullptr,
     "{src}: /routes/0/via/1: same node as the previous item (\"C\")"},
    {"ViaUnreachableNode", R"([{"op": "replace", "path": "/routes/1/via/1", "value": "D"}])",
     nullptr, "{src}: /routes/1/via/1: node \"D\" is not reachable from \"A\" through corridors"},
    {"ViaPointUnknownToward",
     R"([{"op": "replace", "path": "/routes/0/via/2/toward", "value": "X"}])", nullptr,
     "{src}: /routes/0/via/2/toward: unknown node \"X\""},
    {"ViaPointTowardNotNeighbour",
     R"([{"op": "replace", "path": "/routes/0/via/2/toward", "value": "C"}])", nullptr,
     "{src}: /routes/0/via/2/toward: \"C\" is not joined to \"A\" by an edge"},
    {"ViaPointNegativeDistance",
     R"([{"op": "replace", "path": "/routes/0/via/2/distance", "value": -1}])", nullptr,
     "{src}: /routes/0/via/2/distance: must be >= 0, got -1"},
    {"ViaPointDistanceBeyondEdge",
     R"([{"op": "replace", "path": "/routes/0/via/2/distance", "value": 30}])", nullptr,
     "{src}: /routes/0/via/2/distance: must be <= 20 (the length of corridor A-B), got 30"},
    {"ViaPointMissingDistance", R"([{"op": "remove", "path": "/routes/0/via/2/distance"}])",
     nullptr, "{src}: /routes/0/via/2/distance: missing required field"},
    {"ViaPointMissingNode", R"([{"op": "remove", "path": "/routes/0/via/2/node"}])", nullptr,
     "{src}: /routes/0/via/2/node: missing required field"},
    {"ViaPointUnknownField", R"([{"op": "add", "path": "/routes/0/via/2/offset", "value": 0}])",
     nullptr, "{src}: /routes/0/via/2/offset: unknown field (allowed: node, toward, distance)"},
    {"ViaRepeatsPoint", R"([{"op": "add", "path": "/routes/0/via/-",
                            "value": {"node": "A", "toward": "B", "distance": 3.0}}])",
     nullptr, "{src}: /routes/0/via/3: same point as the previous item"},
    {"FaultsUnknownLight",
     R"([{"op": "add", "path": "/faults", "value": {"lights_off": ["N:A", "N:Q"]}}])", nullptr,
     "{src}: /faults/lights_off/1: unknown world light \"N:Q\""},
    {"FaultsLightTwice",
     R"([{"op": "add", "path": "/faults", "value": {"lights_off": ["N:B", "N:B"]}}])", nullptr,
     "{src}: /faults/lights_off/1: light \"N:B\" is listed twice"},
    {"FaultsFractionAboveOne",
     R"([{"op": "add", "path": "/faults", "value": {"lights_off_fraction": 1.5}}])", nullptr,
     "{src}: /faults/lights_off_fraction: must be <= 1, got 1.5"},
    {"FaultsNegativeFraction",
     R"([{"op": "add", "path": "/faults", "value": {"lights_off_fraction": -0.1}}])", nullptr,
     "{src}: /faults/lights_off_fraction: must be >= 0, got -0.1"},
    {"FaultsUnknownField", R"([{"op": "add", "path": "/faults", "value": {"sun": 1}}])", nullptr,
     "{src}: /faults/sun: unknown field (allowed: lights_off, lights_off_fraction)"},
};

class BadScenarioTest : public ::testing::TestWithParam<BadScenario> {};

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
        s.replace(at, from.size(), to);
    return s;
}

TEST_P(BadScenarioTest, ReportsExactMessage) {
    const BadScenario& c = GetParam();
    const ScenarioDir dir(c.name);
    const std::string path = dir.path("bad.scenario.json");
    if (c.patch) {
        // The base must be valid, so that the message comes from the patched field.
        dir.write("base.json", kScenario);
        ASSERT_NO_THROW(loadScenario(dir.path("base.json")));
        writeJsonFileAtomic(path, Json::parse(kScenario).patch(Json::parse(c.patch)));
    } else if (c.raw) {
        dir.write("bad.scenario.json", c.raw);
    }
    std::string what = "<no InputError>";
    try {
        loadScenario(path);
    } catch (const InputError& e) {
        what = e.what();
    }
    const std::string parent = fs::path(path).parent_path().string();
    EXPECT_EQ(what, replaceAll(replaceAll(c.expected, "{src}", path), "{dir}", parent));
}

INSTANTIATE_TEST_SUITE_P(AllFields, BadScenarioTest, ::testing::ValuesIn(kBadScenarios),
                         [](const ::testing::TestParamInfo<BadScenario>& p) {
                             return std::string(p.param.name);
                         });

TEST(BadScenarioTable, MessagesAreDistinct) {
    std::set<std::string> messages;
    for (const BadScenario& c : kBadScenarios)
        EXPECT_TRUE(messages.insert(c.expected).second) << c.name;
}

} // namespace
} // namespace waymark
