#include "route/route.hpp"

#include "base/input_error.hpp"
#include "base/json_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace waymark;
using Json = nlohmann::ordered_json;

namespace {

std::string routeError(const std::string& text) {
    try {
        parseRoute(parseOrderedJsonText(text, "r.json"), "r.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

std::string missionError(const std::string& text) {
    try {
        parseMission(parseOrderedJsonText(text, "m.json"), "m.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

SegmentStep segment(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                    std::optional<int> waypoint = std::nullopt) {
    SegmentStep s;
    s.from = from;
    s.to = to;
    s.waypoint = waypoint;
    return s;
}

const char* kRouteHead = R"("format": "waymark-route", "version": 1, "name": "E to D")";
const char* kMissionHead = R"("format": "waymark-mission", "version": 1, "map_id": "abc")";

} // namespace

TEST(RouteIo, RouteRoundTrips) {
    const Route r{
        "E to D",
        {{"u3", std::nullopt, {0, 0}}, {"u7", "l17", {1.25, -0.5}}, {"u9", "l2", {-3.000001, 2}}}};
    const Json j = routeToJson(r);
    EXPECT_EQ(j["format"], "waymark-route");
    EXPECT_EQ(j["version"], 1);
    EXPECT_TRUE(j["waypoints"][0]["instance"].is_null());
    const Route back = parseRoute(j, "mem");
    EXPECT_EQ(back.name, r.name);
    ASSERT_EQ(back.waypoints.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(back.waypoints[i].light, r.waypoints[i].light);
        EXPECT_EQ(back.waypoints[i].instance, r.waypoints[i].instance);
        EXPECT_EQ(back.waypoints[i].offset, r.waypoints[i].offset);
    }
    EXPECT_EQ(routeToJson(back).dump(), j.dump());
}

TEST(RouteIo, RouteDefaultsAndFiles) {
    const Route r = parseRoute(
        parseOrderedJsonText(
            std::string("{") + kRouteHead +
                R"(, "waypoints": [{"light": "u1"}, {"light": "u2", "instance": null}]})",
            "r"),
        "r");
    ASSERT_EQ(r.waypoints.size(), 2u);
    EXPECT_FALSE(r.waypoints[1].instance);
    EXPECT_EQ(r.waypoints[0].offset, Eigen::Vector2d::Zero());

    const auto dir =
        std::filesystem::temp_directory_path() / ("waymark-route-io-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "route.json").string();
    writeJsonFileAtomic(path, routeToJson(r));
    EXPECT_EQ(routeToJson(loadRoute(path)).dump(), routeToJson(r).dump());
    try {
        loadRoute((dir / "missing.json").string());
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), (dir / "missing.json").string() +
                                             ": cannot open file: No such file or directory");
    }
    std::filesystem::remove_all(dir);
}

TEST(RouteIo, BadRoutesNameTheField) {
    const std::string h = kRouteHead;
    EXPECT_EQ(routeError(R"({"format": "waymark-mission", "version": 1})"),
              "r.json: /format: expected \"waymark-route\", got \"waymark-mission\"");
    EXPECT_EQ(routeError(R"({"format": "waymark-route", "version": 2})"),
              "r.json: /version: unsupported version 2 (this reader supports version 1)");
    EXPECT_EQ(routeError(R"({"format": "waymark-route", "version": 1, "waypoints": []})"),
              "r.json: /name: missing required field");
    EXPECT_EQ(routeError("{" + h + "}"), "r.json: /waypoints: missing required field");
    EXPECT_EQ(routeError("{" + h + R"(, "waypoints": {}})"),
              "r.json: /waypoints: expected an array, got object");
    EXPECT_EQ(routeError("{" + h + R"(, "waypoints": [], "colour": "red"})"),
              "r.json: /colour: unknown field (allowed: format, version, name, waypoints)");
    EXPECT_EQ(routeError("{" + h + R"(, "waypoints": [{"light": "u1"}, {"light": ""}]})"),
              "r.json: /waypoints/1/light: must not be empty");
    EXPECT_EQ(routeError("{" + h + R"(, "waypoints": [{"instance": "l1"}]})"),
              "r.json: /waypoints/0/light: missing required field");
    EXPECT_EQ(routeError("{" + h + R"(, "waypoints": [{"light": "u1", "offset": [1, 2, 3]}]})"),
              "r.json: /waypoints/0/offset: expected [x, y], got 3 values");
    EXPECT_EQ(routeError("{" + h + R"(, "waypoints": [{"light": "u1", "offset": [1, "2"]}]})"),
              "r.json: /waypoints/0/offset/1: expected a number, got string");
    EXPECT_EQ(routeError("{" + h + R"(, "waypoints": [{"light": "u1", "instance": 5}]})"),
              "r.json: /waypoints/0/instance: expected a string, got number");
    EXPECT_EQ(routeError("{" + h + R"(, "waypoints": [{"light": "u1", "ofset": [0, 0]}]})"),
              "r.json: /waypoints/0/ofset: unknown field (allowed: light, instance, offset)");
    EXPECT_EQ(routeError("{" + h + R"(, "waypoints": ["u1"]})"),
              "r.json: /waypoints/0: expected an object, got string");
}

TEST(RouteIo, MissionRoundTrips) {
    Mission m;
    m.map_id = "0123abcd";
    m.name = "E to D";
    m.steps = {segment({0, 0}, {25, 0.2}), JumpStep{"l88", "l17", -0.034567},
               segment({3.5, -1.25}, {3.5, -20}, 1)};
    const Json j = missionToJson(m);
    EXPECT_EQ(j["format"], "waymark-mission");
    EXPECT_EQ(j["steps"][1]["kind"], "jump");
    EXPECT_EQ(j["steps"][1]["rotation"], -0.034567);
    EXPECT_FALSE(j["steps"][0].contains("waypoint"));
    EXPECT_EQ(j["steps"][2]["waypoint"], 1);
    const Mission back = parseMission(j, "mem");
    EXPECT_EQ(back.map_id, m.map_id);
    EXPECT_EQ(back.name, m.name);
    ASSERT_EQ(back.steps.size(), 3u);
    EXPECT_EQ(std::get<SegmentStep>(back.steps[0]).to, Eigen::Vector2d(25, 0.2));
    EXPECT_EQ(std::get<JumpStep>(back.steps[1]).from_light, "l88");
    EXPECT_EQ(std::get<JumpStep>(back.steps[1]).to_light, "l17");
    EXPECT_EQ(std::get<JumpStep>(back.steps[1]).rotation, -0.034567);
    EXPECT_FALSE(std::get<SegmentStep>(back.steps[0]).waypoint);
    EXPECT_EQ(std::get<SegmentStep>(back.steps[2]).waypoint, 1);
    EXPECT_EQ(missionToJson(back).dump(), j.dump());
    EXPECT_EQ(back.counts(), std::make_pair(2, 1));
    EXPECT_NEAR(back.length(), std::hypot(25, 0.2) + 18.75, 1e-12);
}

TEST(RouteIo, MissionJumpWithoutRotationLeavesItToTheRobot) {
    const Mission m = parseMission(
        parseOrderedJsonText(
            std::string("{") + kMissionHead +
                R"(, "steps": [{"kind": "jump", "from_light": "l1", "to_light": "l2"}]})",
            "m"),
        "m");
    ASSERT_EQ(m.steps.size(), 1u);
    EXPECT_TRUE(std::isnan(std::get<JumpStep>(m.steps[0]).rotation));
    EXPECT_EQ(m.name, "");
    // Written back without one (found by tests/fuzz: it was "rotation": null).
    EXPECT_FALSE(missionToJson(m)["steps"][0].contains("rotation"));
}

TEST(RouteIo, BadMissionsNameTheField) {
    const std::string h = kMissionHead;
    EXPECT_EQ(missionError(R"({"format": "waymark-route", "version": 1})"),
              "m.json: /format: expected \"waymark-mission\", got \"waymark-route\"");
    EXPECT_EQ(missionError(R"({"format": "waymark-mission", "version": "1"})"),
              "m.json: /version: expected an integer, got string");
    EXPECT_EQ(missionError(R"({"format": "waymark-mission", "version": 1, "steps": []})"),
              "m.json: /map_id: missing required field");
    EXPECT_EQ(
        missionError(R"({"format": "waymark-mission", "version": 1, "map_id": "", "steps": []})"),
        "m.json: /map_id: must not be empty");
    EXPECT_EQ(missionError("{" + h + R"(, "steps": []})"),
              "m.json: /steps: a mission needs at least one step");
    EXPECT_EQ(missionError("{" + h + R"(, "steps": [{"kind": "teleport"}]})"),
              "m.json: /steps/0/kind: expected \"segment\" or \"jump\", got \"teleport\"");
    EXPECT_EQ(missionError("{" + h + R"(, "steps": [{"from": [0, 0], "to": [1, 0]}]})"),
              "m.json: /steps/0/kind: missing required field");
    EXPECT_EQ(missionError("{" + h + R"(, "steps": [{"kind": "segment", "from": [0, 0]}]})"),
              "m.json: /steps/0/to: missing required field");
    EXPECT_EQ(
        missionError("{" + h + R"(, "steps": [{"kind": "segment", "from": [0], "to": [1, 0]}]})"),
        "m.json: /steps/0/from: expected [x, y], got 1 values");
    // (Segments are still gaining optional fields: only the start of the list is checked.)
    EXPECT_EQ(
        missionError(
            "{" + h +
            R"(, "steps": [{"kind": "segment", "from": [0, 0], "to": [1, 0], "rotation": 1}]})")
            .rfind("m.json: /steps/0/rotation: unknown field (allowed: kind, from, to", 0),
        0u);
    EXPECT_EQ(
        missionError(
            "{" + h +
            R"(, "steps": [{"kind": "segment", "from": [0, 0], "to": [1, 0], "waypoint": -1}]})"),
        "m.json: /steps/0/waypoint: expected an integer from 0 to 2147483647, got -1");
    EXPECT_EQ(
        missionError(
            "{" + h +
            R"(, "steps": [{"kind": "segment", "from": [0, 0], "to": [1, 0], "waypoint": 1.5}]})"),
        "m.json: /steps/0/waypoint: expected an integer, got 1.5");
    EXPECT_EQ(missionError("{" + h +
                           R"(, "steps": [{"kind": "jump", "from_light": "l1", "to_light": ""}]})"),
              "m.json: /steps/0/to_light: must not be empty");
    EXPECT_EQ(
        missionError(
            "{" + h +
            R"(, "steps": [{"kind": "jump", "from_light": "l1", "to_light": "l2", "rotation": "pi"}]})"),
        "m.json: /steps/0/rotation: expected a number, got string");
    EXPECT_EQ(
        missionError(
            "{" + h +
            R"(, "steps": [{"kind": "jump", "from_light": "l1", "to_light": "l2", "from": [0, 0]}]})"),
        "m.json: /steps/0/from: unknown field (allowed: kind, from_light, to_light, rotation)");
    EXPECT_EQ(missionError("{" + h + R"(, "name": 3, "steps": []})"),
              "m.json: /name: expected a string, got number");
}

TEST(RouteIo, MissionReportIsAcceptedAndIgnored) {
    // `route convert` adds its route-health report; the robot parses the file and drives
    // the steps alone, whatever the report holds.
    const std::string steps = R"(, "steps": [{"kind": "segment", "from": [0, 0], "to": [20, 0]}])";
    const Mission m =
        parseMission(parseOrderedJsonText(std::string("{") + kMissionHead + steps +
                                              R"(, "report": {"health": [{"segment": 0, "step": 0,
                                    "length_m": 20, "lights_passed": 0, "longest_gap_m": 20,
                                    "warning": true}], "max_gap_m": 20, "limit_m": 10,
                                    "future_field": [1, 2]}})",
                                          "m"),
                     "m");
    ASSERT_EQ(m.steps.size(), 1u);
    EXPECT_EQ(missionToJson(m).contains("report"), false); // not the mission's own data
    EXPECT_EQ(missionError(std::string("{") + kMissionHead + steps + R"(, "report": [1]})"),
              "m.json: /report: expected an object, got array");
    EXPECT_EQ(
        missionError(std::string("{") + kMissionHead + steps + R"(, "reports": {}})"),
        "m.json: /reports: unknown field (allowed: format, version, map_id, name, steps, report)");
}
