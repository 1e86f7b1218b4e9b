#include "base/input_error.hpp"
#include "base/json_file.hpp"
#include "geometry/angles.hpp"
#include "sim/world.hpp"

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

constexpr double kEps = 1e-12;

World parse(const std::string& text) {
    return parseWorld(parseOrderedJsonText(text, "w"), "w");
}

// The L-shaped world of the placement rule's hand check: A(0,0) - B(20,0) - C(20,12).
const char* const kLWorld = R"({
  "format": "waymark-world", "version": 1, "name": "L",
  "corridors": { "width": 2.4,
                 "nodes": { "A": [0, 0], "B": [20, 0], "C": [20, 12] },
                 "edges": [["A", "B"], ["B", "C"]] },
  "ceiling": { "spacing": 5.0 } })";

void expectLight(const WorldLight& l, const std::string& id, double x, double y, double theta) {
    SCOPED_TRACE(id);
    EXPECT_EQ(l.id, id);
    EXPECT_NEAR(l.x, x, kEps);
    EXPECT_NEAR(l.y, y, kEps);
    // A light is symmetric: only its orientation modulo pi is defined by the rule.
    EXPECT_NEAR(halfTurnDiff(l.theta, theta), 0.0, kEps);
    EXPECT_GE(l.theta, -kPi);
    EXPECT_LT(l.theta, kPi);
}

TEST(WorldTest, AutomaticLightsOnLShapedWorld) {
    const World w = parse(kLWorld);
    ASSERT_TRUE(w.lights_automatic);
    ASSERT_EQ(w.lights.size(), 7u);
    // Node lights first, in node order: A along A->B, B along B->A (its first edge is A-B),
    // C along C->B.
    expectLight(w.lights[0], "N:A", 0, 0, 0);
    expectLight(w.lights[1], "N:B", 20, 0, kPi);
    expectLight(w.lights[2], "N:C", 20, 12, -kPi / 2);
    // A-B: L = 20, m = round(20 / 5) - 1 = 3 lights at 1/4, 2/4, 3/4.
    expectLight(w.lights[3], "E:A-B:1", 5, 0, 0);
    expectLight(w.lights[4], "E:A-B:2", 10, 0, 0);
    expectLight(w.lights[5], "E:A-B:3", 15, 0, 0);
    // B-C: L = 12, m = round(2.4) - 1 = 1 light at the middle, along the corridor.
    expectLight(w.lights[6], "E:B-C:1", 20, 6, kPi / 2);
    // Exact directions: from the node toward the other end, wrapped into [-pi, pi).
    EXPECT_NEAR(w.lights[1].theta, -kPi, kEps);
    EXPECT_NEAR(w.lights[2].theta, -kPi / 2, kEps);
    EXPECT_NEAR(w.lights[6].theta, kPi / 2, kEps);
    for (const WorldLight& l : w.lights) {
        EXPECT_DOUBLE_EQ(l.length, 1.2);
        EXPECT_DOUBLE_EQ(l.width, 0.15);
    }
    EXPECT_EQ(placeAutomaticLights(w).size(), 7u);
}

TEST(WorldTest, AutomaticLightsRoundingAndIsolatedNode) {
    const World w = parse(R"({
      "format": "waymark-world", "version": 1, "name": "r",
      "corridors": { "width": 2,
                     "nodes": { "P": [0, 0], "Q": [0, -12.5], "R": [2, -12.5], "S": [9, 9] },
                     "edges": [["Q", "P"], ["Q", "R"]] },
      "ceiling": { "spacing": 5, "light_length": 0.6, "light_width": 0.3 } })");
    ASSERT_EQ(w.lights.size(), 6u);
    expectLight(w.lights[0], "N:P", 0, 0, -kPi / 2); // first edge Q-P, toward Q
    expectLight(w.lights[1], "N:Q", 0, -12.5, kPi / 2);
    expectLight(w.lights[2], "N:R", 2, -12.5, kPi);
    expectLight(w.lights[3], "N:S", 9, 9, 0); // no edge: theta 0
    EXPECT_EQ(w.lights[3].theta, 0.0);
    // Q->P: L = 12.5, round(2.5) = 3 (half away from zero), m = 2 at 1/3 and 2/3 from Q.
    expectLight(w.lights[4], "E:Q-P:1", 0, -12.5 + 12.5 / 3, kPi / 2);
    expectLight(w.lights[5], "E:Q-P:2", 0, -12.5 + 25.0 / 3, kPi / 2);
    // Q-R: L = 2, round(0.4) - 1 = -1 -> no interior light.
    EXPECT_DOUBLE_EQ(w.lights[5].length, 0.6);
    EXPECT_DOUBLE_EQ(w.lights[5].width, 0.3);
}

TEST(WorldTest, NodeOrderIsFileOrder) {
    const World w = parse(R"({
      "format": "waymark-world", "version": 1, "name": "o",
      "corridors": { "width": 2, "nodes": { "Z": [0, 0], "A": [10, 0], "M": [20, 0] },
                     "edges": [["A", "Z"], ["A", "M"]] } })");
    EXPECT_EQ(w.node_order, (std::vector<std::string>{"Z", "A", "M"}));
    EXPECT_EQ(w.lights.at(0).id, "N:Z");
    EXPECT_EQ(w.lights.at(1).id, "N:A");
    EXPECT_EQ(w.lights.at(2).id, "N:M");
    EXPECT_EQ(w.lights.at(3).id, "E:A-Z:1");
    EXPECT_EQ(w.neighbours("A"), (std::vector<std::string>{"Z", "M"}));
    EXPECT_EQ(w.neighbours("M"), (std::vector<std::string>{"A"}));
    ASSERT_NE(w.findLight("E:A-M:1"), nullptr);
    EXPECT_DOUBLE_EQ(w.findLight("E:A-M:1")->x, 15.0);
    EXPECT_EQ(w.findLight("L1"), nullptr);
}

TEST(WorldTest, ExplicitLightsAndOptionalSections) {
    const World w = parse(R"({
      "format": "waymark-world", "version": 1, "name": "explicit",
      "corridors": { "width": 2.4, "nodes": { "A": [0, 0], "B": [25, 0] },
                     "edges": [["A", "B"]] },
      "ceiling": { "height": 3.0, "spacing": 4.0, "light_length": 1.0, "light_width": 0.2 },
      "lights": [ { "id": "L7", "x": 3.0, "y": 0.5, "theta": 4.0, "length": 1.5, "width": 0.1 },
                  { "id": "L8", "x": 9.0, "y": -0.5, "theta": 3.141592653589793 } ],
      "codes": [ { "label": "A01", "x": 1.0, "y": 1.2, "z": 0.5, "yaw": -1.5708, "size": 0.1 },
                 { "label": "A02", "x": 2.0, "y": 1.2, "yaw": 0 } ],
      "walls": [ [[0, 1.2], [25, 1.2]], [[0, -1.2], [10, -1.2], [10, -5]] ],
      "windows": [ { "x": 12, "y": 0, "radius": 3, "intensity": 0.5 },
                   { "x": 20, "y": 1, "radius": 1.5 } ] })");
    EXPECT_EQ(w.name, "explicit");
    EXPECT_DOUBLE_EQ(w.corridor_width, 2.4);
    EXPECT_DOUBLE_EQ(w.ceiling.height, 3.0);
    EXPECT_DOUBLE_EQ(w.ceiling.spacing, 4.0);
    EXPECT_FALSE(w.lights_automatic);
    ASSERT_EQ(w.lights.size(), 2u);
    EXPECT_EQ(w.lights[0].id, "L7");
    EXPECT_DOUBLE_EQ(w.lights[0].x, 3.0);
    EXPECT_DOUBLE_EQ(w.lights[0].y, 0.5);
    EXPECT_NEAR(w.lights[0].theta, 4.0 - 2 * kPi, kEps); // wrapped into [-pi, pi)
    EXPECT_DOUBLE_EQ(w.lights[0].length, 1.5);
    EXPECT_DOUBLE_EQ(w.lights[0].width, 0.1);
    EXPECT_NEAR(w.lights[1].theta, -kPi, kEps);
    EXPECT_DOUBLE_EQ(w.lights[1].length, 1.0); // ceiling's defaults
    EXPECT_DOUBLE_EQ(w.lights[1].width, 0.2);
    ASSERT_EQ(w.codes.size(), 2u);
    EXPECT_EQ(w.codes[0].label, "A01");
    EXPECT_DOUBLE_EQ(w.codes[0].z, 0.5);
    EXPECT_DOUBLE_EQ(w.codes[0].yaw, -1.5708);
    EXPECT_DOUBLE_EQ(w.codes[0].size, 0.1);
    EXPECT_DOUBLE_EQ(w.codes[1].z, 0.55);
    EXPECT_DOUBLE_EQ(w.codes[1].size, 0.08);
    ASSERT_EQ(w.walls.size(), 2u);
    EXPECT_EQ(w.walls[1].size(), 3u);
    EXPECT_DOUBLE_EQ(w.walls[1][2].y(), -5.0);
    ASSERT_EQ(w.windows.size(), 2u);
    EXPECT_DOUBLE_EQ(w.windows[0].radius, 3.0);
    EXPECT_DOUBLE_EQ(w.windows[0].intensity, 0.5);
    EXPECT_DOUBLE_EQ(w.windows[1].intensity, 1.0);
}

TEST(WorldTest, EmptyLightsArrayMeansNoLights) {
    const World w = parse(R"({
      "format": "waymark-world", "version": 1, "name": "dark",
      "corridors": { "width": 2, "nodes": { "A": [0, 0] }, "edges": [] }, "lights": [] })");
    EXPECT_FALSE(w.lights_automatic);
    EXPECT_TRUE(w.lights.empty());
    EXPECT_DOUBLE_EQ(w.ceiling.spacing, Ceiling{}.spacing);
}

TEST(WorldTest, RoundTripThroughJson) {
    const World a = parse(kLWorld);
    const World b = parseWorld(worldToOrderedJson(a), "again");
    EXPECT_EQ(b.node_order, a.node_order);
    EXPECT_TRUE(b.lights_automatic);
    ASSERT_EQ(b.lights.size(), a.lights.size());
    for (std::size_t i = 0; i < a.lights.size(); ++i)
        EXPECT_EQ(b.lights[i].id, a.lights[i].id);

    World explicitWorld = a;
    explicitWorld.lights_automatic = false;
    explicitWorld.walls = {{{0, 1}, {20, 1}}};
    explicitWorld.windows = {WorldWindow{1, 2, 3, 0.5}};
    explicitWorld.codes = {WorldCode{"K", 1, 2, 0.5, 0.25, 0.1}};
    const nlohmann::json j = worldToJson(explicitWorld);
    EXPECT_EQ(j["format"], "waymark-world");
    EXPECT_EQ(j["version"], 1);
    const World c = parseWorld(j, "sorted");
    EXPECT_FALSE(c.lights_automatic);
    ASSERT_EQ(c.lights.size(), 7u);
    EXPECT_EQ(c.lights[1].id, "N:B");
    EXPECT_DOUBLE_EQ(c.lights[1].theta, a.lights[1].theta);
    EXPECT_EQ(c.walls.size(), 1u);
    EXPECT_DOUBLE_EQ(c.windows.at(0).intensity, 0.5);
    EXPECT_EQ(c.codes.at(0).label, "K");
    EXPECT_DOUBLE_EQ(c.codes.at(0).yaw, 0.25);
}

TEST(WorldTest, LoadWorldReportsErrorsAgainstTheFile) {
    const std::string path = std::string(WAYMARK_TEST_DATA_DIR) + "/bad/unknown_node.world.json";
    try {
        loadWorld(path);
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": /corridors/edges/1/1: unknown node \"D\"");
        EXPECT_EQ(e.pointer(), "/corridors/edges/1/1");
    }
    const std::string syntax = std::string(WAYMARK_TEST_DATA_DIR) + "/bad/syntax.world.json";
    try {
        loadWorld(syntax);
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 5);
        EXPECT_EQ(e.column(), 37); // the closing quote of the unexpected "nodes"
    }
}

// --- Bad input: every malformed field has its own message.

// The base world every bad case modifies: valid, with every optional section present.
const char* const kBaseWorld = R"({
  "format": "waymark-world", "version": 1, "name": "base",
  "corridors": { "width": 2.4,
                 "nodes": { "A": [0, 0], "B": [20, 0], "C": [20, 12] },
                 "edges": [["A", "B"], ["B", "C"]] },
  "ceiling": { "height": 2.6, "spacing": 5.0, "light_length": 1.2, "light_width": 0.15 },
  "lights": [ { "id": "L1", "x": 5, "y": 0, "theta": 0 },
              { "id": "L2", "x": 10, "y": 0, "theta": 0, "length": 1.0, "width": 0.2 } ],
  "codes": [ { "label": "A01", "x": 1, "y": 1.2, "yaw": -1.5708 } ],
  "walls": [ [[0, 1.2], [20, 1.2]] ],
  "windows": [ { "x": 10, "y": 0, "radius": 2 } ] })";

struct BadWorld {
    const char* name;
    const char* patch;    // RFC 6902 patch applied to kBaseWorld, or nullptr
    const char* raw;      // the whole file instead, or nullptr (both null: no file)
    const char* expected; // what() after "<file>: "
};

const BadWorld kBadWorlds[] = {
    {"MissingFile", nullptr, nullptr, "cannot open file: No such file or directory"},
    {"SyntaxError", nullptr, "{\n  \"format\": \"waymark-world\",\n  \"version\": 1,,\n}",
     "3:16: syntax error while parsing object key - unexpected ','; expected string literal"},
    {"TopLevelArray", nullptr, "[]", "expected a JSON object at the top level, got array"},
    {"MissingFormat", R"([{"op": "remove", "path": "/format"}])", nullptr,
     "/format: missing required field"},
    {"WrongFormat", R"([{"op": "replace", "path": "/format", "value": "waymark-scenario"}])",
     nullptr, "/format: expected \"waymark-world\", got \"waymark-scenario\""},
    {"UnknownVersion", R"([{"op": "replace", "path": "/version", "value": 2}])", nullptr,
     "/version: unsupported version 2 (this reader supports version 1)"},
    {"VersionString", R"([{"op": "replace", "path": "/version", "value": "1"}])", nullptr,
     "/version: expected an integer, got string"},
    {"VersionFraction", R"([{"op": "replace", "path": "/version", "value": 1.5}])", nullptr,
     "/version: expected an integer, got 1.5"},
    {"UnknownTopLevelField", R"([{"op": "add", "path": "/ligths", "value": []}])", nullptr,
     "/ligths: unknown field (allowed: format, version, name, corridors, ceiling, lights, codes, "
     "walls, windows, doors, obstacles)"},
    {"MissingName", R"([{"op": "remove", "path": "/name"}])", nullptr,
     "/name: missing required field"},
    {"NameNotString", R"([{"op": "replace", "path": "/name", "value": 5}])", nullptr,
     "/name: expected a string, got number"},
    {"EmptyName", R"([{"op": "replace", "path": "/name", "value": ""}])", nullptr,
     "/name: must not be empty"},
    {"MissingCorridors", R"([{"op": "remove", "path": "/corridors"}])", nullptr,
     "/corridors: missing required field"},
    {"CorridorsNotObject", R"([{"op": "replace", "path": "/corridors", "value": []}])", nullptr,
     "/corridors: expected an object, got array"},
    {"UnknownCorridorField", R"([{"op": "add", "path": "/corridors/height", "value": 1}])", nullptr,
     "/corridors/height: unknown field (allowed: width, nodes, edges)"},
    {"MissingWidth", R"([{"op": "remove", "path": "/corridors/width"}])", nullptr,
     "/corridors/width: missing required field"},
    {"NegativeWidth", R"([{"op": "replace", "path": "/corridors/width", "value": -1}])", nullptr,
     "/corridors/width: must be > 0, got -1"},
    {"ZeroWidth", R"([{"op": "replace", "path": "/corridors/width", "value": 0}])", nullptr,
     "/corridors/width: must be > 0, got 0"},
    {"WidthString", R"([{"op": "replace", "path": "/corridors/width", "value": "wide"}])", nullptr,
     "/corridors/width: expected a number, got string"},
    {"NodesArray", R"([{"op": "replace", "path": "/corridors/nodes", "value": []}])", nullptr,
     "/corridors/nodes: expected an object, got array"},
    {"NoNodes", R"([{"op": "replace", "path": "/corridors/nodes", "value": {}},
                   {"op": "replace", "path": "/corridors/edges", "value": []}])",
     nullptr, "/corridors/nodes: must contain at least one node"},
    {"NodeOneNumber", R"([{"op": "replace", "path": "/corridors/nodes/B", "value": [20]}])",
     nullptr, "/corridors/nodes/B: expected 2 numbers [x, y], got 1 item"},
    {"NodeThreeNumbers",
     R"([{"op": "replace", "path": "/corridors/nodes/B", "value": [20, 0, 1]}])", nullptr,
     "/corridors/nodes/B: expected 2 numbers [x, y], got 3 items"},
    {"NodeCoordinateString",
     R"([{"op": "replace", "path": "/corridors/nodes/B", "value": [20, "0"]}])", nullptr,
     "/corridors/nodes/B/1: expected a number, got string"},
    {"NodeNotArray", R"([{"op": "replace", "path": "/corridors/nodes/B", "value": "x"}])", nullptr,
     "/corridors/nodes/B: expected an array [x, y], got string"},
    {"NodeNameEscaped",
     R"([{"op": "add", "path": "/corridors/nodes/a~1b~0c", "value": [null, 1]}])", nullptr,
     "/corridors/nodes/a~1b~0c/0: expected a number, got null"},
    {"EmptyNodeName", R"([{"op": "add", "path": "/corridors/nodes/", "value": [1, 1]}])", nullptr,
     "/corridors/nodes/: node name must not be empty"},
    {"MissingEdges", R"([{"op": "remove", "path": "/corridors/edges"}])", nullptr,
     "/corridors/edges: missing required field"},
    {"EdgesObject", R"([{"op": "replace", "path": "/corridors/edges", "value": {}}])", nullptr,
     "/corridors/edges: expected an array, got object"},
    {"EdgeUnknownNode", R"([{"op": "replace", "path": "/corridors/edges/1/1", "value": "X"}])",
     nullptr, "/corridors/edges/1/1: unknown node \"X\""},
    {"EdgeToItself", R"([{"op": "replace", "path": "/corridors/edges/1", "value": ["A", "A"]}])",
     nullptr, "/corridors/edges/1: edge joins node \"A\" to itself"},
    {"DuplicateEdgeReversed",
     R"([{"op": "add", "path": "/corridors/edges/-", "value": ["C", "B"]}])", nullptr,
     "/corridors/edges/2: duplicate edge C-B (same as /corridors/edges/1)"},
    {"DuplicateEdgeSame", R"([{"op": "add", "path": "/corridors/edges/-", "value": ["A", "B"]}])",
     nullptr, "/corridors/edges/2: duplicate edge A-B (same as /corridors/edges/0)"},
    {"EdgeOneName", R"([{"op": "replace", "path": "/corridors/edges/0", "value": ["A"]}])", nullptr,
     "/corridors/edges/0: expected 2 node names [from, to], got 1 item"},
    {"EdgeNotArray", R"([{"op": "replace", "path": "/corridors/edges/0", "value": "A-B"}])",
     nullptr, "/corridors/edges/0: expected an array [from, to], got string"},
    {"EdgeNameNumber", R"([{"op": "replace", "path": "/corridors/edges/0/0", "value": 1}])",
     nullptr, "/corridors/edges/0/0: expected a string, got number"},
    {"ZeroLengthEdge", R"([{"op": "add", "path": "/corridors/nodes/D", "value": [20, 0]},
                          {"op": "add", "path": "/corridors/edges/-", "value": ["B", "D"]}])",
     nullptr, "/corridors/edges/2: edge B-D has zero length (both nodes are at the same position)"},
    {"CeilingNotObject", R"([{"op": "replace", "path": "/ceiling", "value": 2.6}])", nullptr,
     "/ceiling: expected an object, got number"},
    {"CeilingZeroSpacing", R"([{"op": "replace", "path": "/ceiling/spacing", "value": 0}])",
     nullptr, "/ceiling/spacing: must be > 0, got 0"},
    {"CeilingNegativeHeight", R"([{"op": "replace", "path": "/ceiling/height", "value": -2.5}])",
     nullptr, "/ceiling/height: must be > 0, got -2.5"},
    {"CeilingLengthString", R"([{"op": "replace", "path": "/ceiling/light_length", "value": "x"}])",
     nullptr, "/ceiling/light_length: expected a number, got string"},
    {"CeilingNegativeLightWidth",
     R"([{"op": "replace", "path": "/ceiling/light_width", "value": -0.1}])", nullptr,
     "/ceiling/light_width: must be > 0, got -0.1"},
    {"CeilingUnknownField", R"([{"op": "add", "path": "/ceiling/colour", "value": "white"}])",
     nullptr,
     "/ceiling/colour: unknown field (allowed: height, spacing, light_length, "
     "light_width)"},
    {"LightsObject", R"([{"op": "replace", "path": "/lights", "value": {}}])", nullptr,
     "/lights: expected an array, got object"},
    {"LightNotObject", R"([{"op": "replace", "path": "/lights/0", "value": 3}])", nullptr,
     "/lights/0: expected an object, got number"},
    {"DuplicateLightId", R"([{"op": "replace", "path": "/lights/1/id", "value": "L1"}])", nullptr,
     "/lights/1/id: duplicate light id \"L1\" (first used at /lights/0/id)"},
    {"LightMissingId", R"([{"op": "remove", "path": "/lights/0/id"}])", nullptr,
     "/lights/0/id: missing required field"},
    {"LightEmptyId", R"([{"op": "replace", "path": "/lights/0/id", "value": ""}])", nullptr,
     "/lights/0/id: must not be empty"},
    {"LightMissingX", R"([{"op": "remove", "path": "/lights/0/x"}])", nullptr,
     "/lights/0/x: missing required field"},
    {"LightThetaString", R"([{"op": "replace", "path": "/lights/1/theta", "value": "0"}])", nullptr,
     "/lights/1/theta: expected a number, got string"},
    {"LightNegativeLength", R"([{"op": "replace", "path": "/lights/1/length", "value": -1}])",
     nullptr, "/lights/1/length: must be > 0, got -1"},
    {"LightZeroWidth", R"([{"op": "replace", "path": "/lights/1/width", "value": 0}])", nullptr,
     "/lights/1/width: must be > 0, got 0"},
    {"LightUnknownField", R"([{"op": "add", "path": "/lights/0/z", "value": 2.6}])", nullptr,
     "/lights/0/z: unknown field (allowed: id, x, y, theta, length, width)"},
    {"CodeZeroSize", R"([{"op": "add", "path": "/codes/0/size", "value": 0}])", nullptr,
     "/codes/0/size: must be > 0, got 0"},
    {"CodeDuplicateLabel",
     R"([{"op": "add", "path": "/codes/-", "value": {"label": "A01", "x": 2, "y": 1, "yaw": 0}}])",
     nullptr, "/codes/1/label: duplicate code label \"A01\" (first used at /codes/0/label)"},
    {"CodeMissingYaw", R"([{"op": "remove", "path": "/codes/0/yaw"}])", nullptr,
     "/codes/0/yaw: missing required field"},
    {"CodeZString", R"([{"op": "add", "path": "/codes/0/z", "value": "low"}])", nullptr,
     "/codes/0/z: expected a number, got string"},
    {"CodeUnknownField", R"([{"op": "add", "path": "/codes/0/text", "value": "A01"}])", nullptr,
     "/codes/0/text: unknown field (allowed: label, x, y, z, yaw, size)"},
    {"WallOnePoint", R"([{"op": "replace", "path": "/walls/0", "value": [[0, 1]]}])", nullptr,
     "/walls/0: a wall needs at least 2 points, got 1"},
    {"WallPointThreeNumbers", R"([{"op": "replace", "path": "/walls/0/1", "value": [0, 1, 2]}])",
     nullptr, "/walls/0/1: expected 2 numbers [x, y], got 3 items"},
    {"WallNotArray", R"([{"op": "replace", "path": "/walls/0", "value": {"x": 1}}])", nullptr,
     "/walls/0: expected an array of points [[x, y], ...], got object"},
    {"WindowZeroRadius", R"([{"op": "replace", "path": "/windows/0/radius", "value": 0}])", nullptr,
     "/windows/0/radius: must be > 0, got 0"},
    {"WindowMissingRadius", R"([{"op": "remove", "path": "/windows/0/radius"}])", nullptr,
     "/windows/0/radius: missing required field"},
    {"WindowNegativeIntensity", R"([{"op": "add", "path": "/windows/0/intensity", "value": -0.5}])",
     nullptr, "/windows/0/intensity: must be >= 0, got -0.5"},
    {"WindowUnknownField", R"([{"op": "add", "path": "/windows/0/r", "value": 1}])", nullptr,
     "/windows/0/r: unknown field (allowed: x, y, radius, intensity)"},
};

class BadWorldTest : public ::testing::TestWithParam<BadWorld> {};

TEST_P(BadWorldTest, ReportsExactMessage) {
    const BadWorld& c = GetParam();
    const fs::path dir = fs::temp_directory_path() /
                         ("waymark_world_test_" + std::to_string(::getpid()) + "_" + c.name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string path = (dir / "bad.world.json").string();
    if (c.patch) {
        // Make sure the base itself is valid, so the message comes from the patched field.
        const Json base = parseOrderedJsonText(kBaseWorld, "base");
        ASSERT_NO_THROW(parseWorld(base, "base"));
        writeJsonFileAtomic(path, base.patch(Json::parse(c.patch)));
    } else if (c.raw) {
        std::ofstream(path, std::ios::binary) << c.raw;
    }
    std::string what = "<no InputError>";
    try {
        loadWorld(path);
    } catch (const InputError& e) {
        what = e.what();
    }
    fs::remove_all(dir);
    EXPECT_EQ(what, path + ": " + c.expected);
}

INSTANTIATE_TEST_SUITE_P(AllFields, BadWorldTest, ::testing::ValuesIn(kBadWorlds),
                         [](const ::testing::TestParamInfo<BadWorld>& p) {
                             return std::string(p.param.name);
                         });

TEST(BadWorldTable, MessagesAreDistinct) {
    std::set<std::string> messages;
    for (const BadWorld& c : kBadWorlds)
        EXPECT_TRUE(messages.insert(c.expected).second) << c.name;
}

} // namespace
} // namespace waymark
