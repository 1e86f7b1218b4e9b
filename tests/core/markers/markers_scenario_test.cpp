// The markers scenario: its file format (the corridor sample, precise errors) and a whole run
// on a small corridor scenario (learning from rendered frames, then navigating a task).
#include "base/input_error.hpp"
#include "eval/markers_scenario_runner.hpp"
#include "sim/scenario.hpp"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

using namespace waymark;

namespace {

const std::string kSample =
    WAYMARK_SOURCE_DIR "/resources/scenarios/corridor-markers.scenario.json";

nlohmann::ordered_json sampleJson() {
    std::ifstream in(kSample);
    return nlohmann::ordered_json::parse(in);
}

// Returns the InputError message of parsing `j` as the sample's neighbour.
std::string parseError(const nlohmann::ordered_json& j) {
    try {
        parseScenario(j, "s.json", WAYMARK_SOURCE_DIR "/resources/scenarios");
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

} // namespace

TEST(MarkersScenario, ReadsTheCorridorSample) {
    const Scenario s = loadScenario(kSample);
    ASSERT_TRUE(s.markers.has_value());
    const MarkersSpec& m = *s.markers;
    EXPECT_EQ(s.world.codes.size(), 7u);
    EXPECT_DOUBLE_EQ(m.robot.move_length, 0.75);
    ASSERT_EQ(m.robot.wear.size(), 3u);
    EXPECT_EQ(m.robot.wear[0].name, "NAO A"); // file order kept
    EXPECT_EQ(m.robot.wear[2].name, "NAO C");
    EXPECT_DOUBLE_EQ(m.robot.wear[1].distance_scale, 0.92);
    EXPECT_EQ(m.robot.camera.width, 1280);
    EXPECT_DOUBLE_EQ(m.robot.camera.hfov_deg, 60.9);
    EXPECT_EQ(m.learn.observation_points.size(), 4u);
    EXPECT_EQ(m.learn.images_per_code, 15);
    ASSERT_EQ(m.tasks.size(), 1u);
    EXPECT_EQ(m.tasks[0].runs_per_robot, 5);
    EXPECT_DOUBLE_EQ((m.tasks[0].to - m.tasks[0].from.t).norm(), 5.0);
}

TEST(MarkersScenario, BadFieldsAreNamed) {
    auto j = sampleJson();
    j["robot"]["wear"]["NAO A"]["heading_sd"] = -1;
    EXPECT_NE(parseError(j).find("/robot/wear/NAO A/heading_sd"), std::string::npos)
        << parseError(j);
    j = sampleJson();
    j["learn"]["images_per_code"] = 0;
    EXPECT_NE(parseError(j).find("/learn/images_per_code: must be between 1 and 1000, got 0"),
              std::string::npos)
        << parseError(j);
    j = sampleJson();
    j["learn"]["observation_points"][1]["name"] = "O1";
    EXPECT_NE(parseError(j).find("duplicate observation point \"O1\""), std::string::npos)
        << parseError(j);
    j = sampleJson();
    j["tasks"][0]["from"] = {1, 2, 3, 4};
    EXPECT_NE(parseError(j).find("/tasks/0/from: expected [x, y] or [x, y, theta], got 4 numbers"),
              std::string::npos)
        << parseError(j);
    j = sampleJson();
    j["robot"]["legs"] = 2;
    EXPECT_NE(parseError(j).find("legs"), std::string::npos) << parseError(j);
    j = sampleJson();
    j["world"] = {{"format", "waymark-world"},
                  {"version", 1},
                  {"name", "bare"},
                  {"corridors",
                   {{"width", 2}, {"nodes", {{"A", {0, 0}}}}, {"edges", nlohmann::json::array()}}}};
    EXPECT_NE(parseError(j).find("the markers modality needs a world with codes"),
              std::string::npos)
        << parseError(j);
}

TEST(MarkersScenario, CorridorMiniLearnsEveryCodeAndReachesTheGoal) {
    const Scenario s =
        loadScenario(WAYMARK_TEST_DATA_DIR "/markers_scenarios/corridor-mini.scenario.json");
    const MarkersRunOutput out = runMarkersScenario(s);
    const auto& l = out.report["learning"];
    EXPECT_EQ(l["codes_in_world"], 7);
    EXPECT_EQ(l["codes_mapped"], 7);
    EXPECT_EQ(l["global_maps"], 1);
    EXPECT_LT(l["mean_code_error_m"].get<double>(), 0.05);
    ASSERT_EQ(out.report["tasks"].size(), 1u);
    const auto& run = out.report["tasks"][0]["runs"][0];
    EXPECT_EQ(run["robot"], "worn");
    EXPECT_TRUE(run["reached"].get<bool>()) << run.dump();
    EXPECT_LT(run["final_error_m"].get<double>(), 0.15); // 0.1 m arrival + localisation
    EXPECT_GT(run["pose_estimates"].get<int>(), 3);
    EXPECT_GT(run["duration_s"].get<double>(), 5.0 / 0.1); // at least 5 m at walking speed
    // The summary holds the run and the average line.
    const std::string table = markersSummary(out.report);
    EXPECT_NE(table.find("worn"), std::string::npos) << table;
    EXPECT_NE(table.find("avg."), std::string::npos) << table;
}

// The runner's head images go through the spec's detector, the robot-frame one unless changed:
// with no candidate allowed the same corridor maps no code.
TEST(MarkersScenario, HeadImagesUseTheRobotFrameDetector) {
    Scenario s =
        loadScenario(WAYMARK_TEST_DATA_DIR "/markers_scenarios/corridor-mini.scenario.json");
    EXPECT_EQ(s.markers->robot.code_detector, CodeDetectorParams::forRobotFrames());
    s.markers->robot.code_detector.max_candidates = 0;
    const MarkersRunOutput out = runMarkersScenario(s);
    EXPECT_EQ(out.report["learning"]["codes_mapped"], 0) << out.report["learning"].dump();
}

// Automatic learning (learn.mode "auto"): the robot starts at one end of the corridor and
// chooses its own points; it maps every code, as the supervised tour does, in one global map,
// without walking through a wall, and the map is good enough to reach the goal.
TEST(MarkersScenario, AutomaticLearningMapsEveryCodeOfTheCorridor) {
    auto j = nlohmann::ordered_json::parse(
        std::ifstream(WAYMARK_TEST_DATA_DIR "/markers_scenarios/corridor-mini.scenario.json"));
    j["learn"] = {{"mode", "auto"}, {"start", {0.5, 0.0, 0.0}}, {"images_per_code", 15}};
    const Scenario s = parseScenario(j, WAYMARK_TEST_DATA_DIR "/markers_scenarios/auto.json",
                                     WAYMARK_TEST_DATA_DIR "/markers_scenarios");
    ASSERT_TRUE(s.markers->learn.automatic);
    const MarkersRunOutput out = runMarkersScenario(s);
    const auto& l = out.report["learning"];
    EXPECT_EQ(l["mode"], "auto");
    EXPECT_EQ(l["codes_mapped"], 7) << l.dump();
    EXPECT_EQ(l["global_maps"], 1);
    EXPECT_LT(l["mean_code_error_m"].get<double>(), 0.03);
    EXPECT_EQ(l["wall_crossings"]["count"], 0) << l["wall_crossings"].dump();
    EXPECT_FALSE(l.contains("stopped")) << l.dump(); // it ended because nothing was left
    // Its own names, more than the start's two (the start and the turn about).
    ASSERT_GE(l["points"].size(), 3u);
    EXPECT_EQ(l["points"][0]["name"], "P1");
    EXPECT_EQ(out.map.local_maps[1].walked_from, "P1");
    ASSERT_FALSE(out.map.global_maps[0].passages.empty());
    const auto& run = out.report["tasks"][0]["runs"][0];
    EXPECT_TRUE(run["reached"].get<bool>()) << run.dump();
}

// Two rooms joined by a 0.8 m door, no code of the second readable from the first: the robot
// finds the door with its sonar scan, steps through, and the point past it, reading none of
// the map's codes, joins the map by dead reckoning, and the robot walks straight back in short
// steps, sweeping at each, to join the two rooms by a second walk. Every code mapped, one map, no
// wall crossed, and the map leads from room to room. (Without the scan it mapped the first room's 4
// codes and stopped.)
TEST(MarkersScenario, AutomaticLearningFindsTheDoorToARoomNoCodeIsSeenInto) {
    const Scenario s =
        loadScenario(WAYMARK_TEST_DATA_DIR "/markers_scenarios/door-mini-auto.scenario.json");
    const MarkersRunOutput out = runMarkersScenario(s);
    const auto& l = out.report["learning"];
    EXPECT_EQ(l["codes_mapped"], 8) << l.dump();
    EXPECT_EQ(l["global_maps"], 1);
    EXPECT_LT(l["mean_code_error_m"].get<double>(), 0.06);
    EXPECT_EQ(l["wall_crossings"]["count"], 0) << l["wall_crossings"].dump();
    EXPECT_FALSE(l.contains("stopped")) << l.dump();
    const auto walked = std::count_if(out.map.local_maps.begin(), out.map.local_maps.end(),
                                      [](const LocalMap& m) { return m.walked_pose.has_value(); });
    EXPECT_GE(walked, 1);
    // The first point past the door (only room b's codes) is walked back from by dead
    // reckoning, in stops at most 0.5 m apart, each walked from the one before: one of them
    // reads room a's codes, and so holds the second walk.
    const auto roomB = [](const LocalMap& m) {
        return !m.codes.empty() && std::all_of(m.codes.begin(), m.codes.end(),
                                               [](const auto& c) { return c.label[0] == 'B'; });
    };
    const auto past = std::find_if(out.map.local_maps.begin(), out.map.local_maps.end(),
                                   [&](const LocalMap& m) { return roomB(m) && m.walked_pose; });
    ASSERT_NE(past, out.map.local_maps.end());
    std::set<std::string> chain = {past->observation_point};
    bool readsA = false;
    for (auto m = std::next(past); m != out.map.local_maps.end(); ++m)
        if (m->walked_pose && chain.count(m->walked_from) && m->walked_pose->t.norm() <= 0.51) {
            chain.insert(m->observation_point);
            readsA = readsA || std::any_of(m->codes.begin(), m->codes.end(),
                                           [](const auto& c) { return c.label[0] == 'A'; });
        }
    EXPECT_GE(chain.size(), 3u); // the room's point and two stops at least
    EXPECT_TRUE(readsA);
    const auto& run = out.report["tasks"][0]["runs"][0];
    EXPECT_TRUE(run["reached"].get<bool>()) << run.dump();
}

// The same two rooms learned by a robot that veers 0.05 rad every move: the 16 turns of its
// sonar scan leave the door's direction about 0.4 rad off when it comes back to step through,
// and the sonars hear the wall beside the door. It looks about (in 0.07 rad steps up to 0.42
// either way), finds the door and maps both rooms. (Giving the opening up at once, it mapped
// the first room's 4 codes and stopped.)
TEST(MarkersScenario, AutomaticLearningLooksAboutForADoorItsTurnsMissed) {
    const Scenario s = loadScenario(WAYMARK_TEST_DATA_DIR
                                    "/markers_scenarios/door-mini-veering-auto.scenario.json");
    const MarkersRunOutput out = runMarkersScenario(s);
    const auto& l = out.report["learning"];
    EXPECT_EQ(l["codes_mapped"], 8) << l.dump();
    EXPECT_EQ(l["global_maps"], 1);
    EXPECT_LT(l["mean_code_error_m"].get<double>(), 0.08) << l.dump();
}

// The second room is 5 m deep and its codes stand on its far walls: from the first place past
// the door they are all beyond the proven range (3 m). The robot walks on into the room along
// the same line and looks again, and joins it by dead reckoning: 7/7 codes at 0.10 m mean.
// (Walking back instead, it came through at the fourth try after five discarded points, and
// the codes sat 0.45 m off, room b's up to 0.60 m.)
TEST(MarkersScenario, AutomaticLearningWalksOnWhereARoomsCodesAreTooFar) {
    const Scenario s =
        loadScenario(WAYMARK_TEST_DATA_DIR "/markers_scenarios/door-deep-auto.scenario.json");
    const MarkersRunOutput out = runMarkersScenario(s);
    const auto& l = out.report["learning"];
    EXPECT_EQ(l["codes_mapped"], 7) << l.dump();
    EXPECT_EQ(l["global_maps"], 1);
    EXPECT_LT(l["mean_code_error_m"].get<double>(), 0.15) << l.dump();
    for (const char* b : {"B1", "B2", "B3"})
        EXPECT_LT(l["code_errors_m"][b].get<double>(), 0.2) << b;
}

// A room off a hall like office-wing's room b: from the doorway the hall's codes on the door's
// wall are in line with it, and the hall's far wall is 4 m off, so no stop of the walk back
// from the room (joined by dead reckoning) reads codes of both sides. The robot works out a
// spot in the hall that should read a room code through the door with hall codes, walks there
// head on and sweeps: the room is then fixed by code positions, 19/19 codes at 0.2 cm mean,
// the room's within 0.4 cm. (Without the link spot the room hung on its walks: 1.8 cm mean,
// the room's codes up to 3.3 cm off.)
TEST(MarkersScenario, AutomaticLearningLinksARoomAtASpotBesideItsDoor) {
    const Scenario s =
        loadScenario(WAYMARK_TEST_DATA_DIR "/markers_scenarios/door-link-auto.scenario.json");
    const MarkersRunOutput out = runMarkersScenario(s);
    const auto& l = out.report["learning"];
    EXPECT_EQ(l["codes_mapped"], 19) << l.dump();
    EXPECT_EQ(l["global_maps"], 1);
    EXPECT_LT(l["mean_code_error_m"].get<double>(), 0.01) << l.dump();
    for (const char* r : {"R1", "R2", "R3", "R4", "R5"})
        EXPECT_LT(l["code_errors_m"][r].get<double>(), 0.015) << r;
    const auto room = [](const auto& c) { return c.label[0] == 'R'; };
    const auto bothSides = [&](const LocalMap& m) {
        return std::any_of(m.codes.begin(), m.codes.end(), room) &&
               !std::all_of(m.codes.begin(), m.codes.end(), room);
    };
    // The room's point joined by dead reckoning, and the stops walked back from it (at most
    // 0.5 m apart, each walked from the one before): none reads both sides ...
    const auto past =
        std::find_if(out.map.local_maps.begin(), out.map.local_maps.end(), [&](const LocalMap& m) {
            return !m.codes.empty() && m.walked_pose &&
                   std::all_of(m.codes.begin(), m.codes.end(), room);
        });
    ASSERT_NE(past, out.map.local_maps.end());
    std::set<std::string> chain = {past->observation_point};
    auto m = std::next(past);
    for (; m != out.map.local_maps.end() && m->walked_pose && chain.count(m->walked_from) &&
           m->walked_pose->t.norm() <= 0.51;
         ++m) {
        chain.insert(m->observation_point);
        EXPECT_FALSE(bothSides(*m)) << m->observation_point;
    }
    EXPECT_GE(chain.size(), 3u);
    // ... the next point, at the link spot walked to from one of them, does.
    ASSERT_NE(m, out.map.local_maps.end());
    EXPECT_TRUE(chain.count(m->walked_from)) << m->observation_point << " from " << m->walked_from;
    EXPECT_TRUE(bothSides(*m)) << m->observation_point;
    const auto& run = out.report["tasks"][0]["runs"][0];
    EXPECT_TRUE(run["within_done_tolerance"].get<bool>()) << run.dump();
}

TEST(MarkersScenario, AutomaticLearningFieldsAreChecked) {
    auto j = sampleJson();
    j["learn"]["mode"] = "auto";
    EXPECT_NE(parseError(j).find("/learn/observation_points: automatic learning chooses its own "
                                 "observation points"),
              std::string::npos)
        << parseError(j);
    j["learn"].erase("observation_points");
    EXPECT_NE(parseError(j).find("/learn/start"), std::string::npos) << parseError(j);
    j["learn"]["mode"] = "roaming";
    EXPECT_NE(parseError(j).find("/learn/mode: expected \"supervised\" or \"auto\""),
              std::string::npos)
        << parseError(j);
    j = sampleJson();
    j["learn"]["start"] = {0, 0};
    EXPECT_NE(parseError(j).find("/learn/start: only automatic learning"), std::string::npos)
        << parseError(j);
}
