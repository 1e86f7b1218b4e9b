// The runtime's markers modality: learning at observation points over ticks, the marker map,
// destination missions navigated from rendered head-camera images.
#include "base/sha256.hpp"
#include "eval/markers_scenario_runner.hpp"
#include "markers/marker_mission.hpp"
#include "markers/marker_navigation.hpp"
#include "robot/lights_modality.hpp"
#include "robot/markers_modality.hpp"
#include "robot/robot_runtime.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_runtime_config.hpp"
#include "sim/sim_backend.hpp"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

// learn.mark as the daemon sends it: an observation point (markers) or a crossing (lights).
CommandResult markPoint(RobotRuntime& rt, const std::string& name, std::uint64_t& ticket) {
    return rt.mark(protocol::LearnMark{std::nullopt, name}, ticket);
}
CommandResult markCrossing(RobotRuntime& rt, const std::string& label) {
    std::uint64_t ticket = 0;
    return rt.mark(protocol::LearnMark{label, std::nullopt}, ticket);
}

Scenario corridor() {
    return loadScenario(WAYMARK_SOURCE_DIR
                        "/tests/data/markers_scenarios/corridor-mini.scenario.json");
}

std::unique_ptr<RobotRuntime> runtime(const Scenario& s) {
    return std::make_unique<RobotRuntime>(std::make_unique<SimBackend>(s, s.seed),
                                          runtimeConfigFor(s));
}

SimBackend& sim(RobotRuntime& rt) {
    return dynamic_cast<SimBackend&>(rt.backend());
}

// Runs ticks until the sweep of `ticket` ends; returns its outcome.
MarkOutcome waitMark(RobotRuntime& rt, std::uint64_t ticket) {
    for (int i = 0; i < 20000; ++i) {
        rt.tick();
        for (auto& o : rt.takeMarkOutcomes())
            if (o.ticket == ticket)
                return o;
    }
    ADD_FAILURE() << "the sweep did not end";
    return {};
}

// Carries the robot to each named observation point of the scenario and learns it there.
void learnPoints(RobotRuntime& rt, const Scenario& s, const std::vector<std::string>& names) {
    for (const auto& name : names) {
        const auto& points = s.markers->learn.observation_points;
        const auto p = std::find_if(points.begin(), points.end(),
                                    [&](const auto& o) { return o.name == name; });
        ASSERT_NE(p, points.end());
        ASSERT_FALSE(rt.checkCarry());
        sim(rt).place(p->pose);
        std::uint64_t ticket = 0;
        ASSERT_FALSE(markPoint(rt, name, ticket));
        EXPECT_EQ(rt.teleop(0.1, 0)->code, "bad-state"); // it stands still while sweeping
        const MarkOutcome o = waitMark(rt, ticket);
        ASSERT_FALSE(o.error) << o.error->message;
        EXPECT_EQ(o.reply.observation_point, name);
        EXPECT_GE(o.reply.codes.size(), 2u) << protocol::toFields(o.reply).dump();
    }
}

std::string upload(RobotRuntime& rt, const MarkerMission& m, std::string& id) {
    const std::string text = markerMissionToJson(m).dump();
    const auto r = rt.uploadMission(text, sha256Hex(text), id);
    return r ? r->code : "";
}

// Ticks until mission `id` ends; returns its end event (state Running when it did not end).
protocol::MissionEvent runMission(RobotRuntime& rt, const std::string& id, int maxTicks) {
    for (int i = 0; i < maxTicks; ++i) {
        rt.tick();
        for (const auto& e : rt.takeEvents())
            if (const auto* m = std::get_if<protocol::MissionEvent>(&e);
                m && m->id == id && m->state != protocol::MissionState::Running)
                return *m;
    }
    return {id, protocol::MissionState::Running, "", std::nullopt};
}

} // namespace

// The markers scenario runner is the daemon's runtime on the simulated humanoid, not a loop of
// its own: a run redone by hand here (the report's seed, global map and destination, the same
// marker map, the robot carried to the task's start) ends at the same true pose, at the same
// robot time, a whole number of control periods after its start.
TEST(RobotRuntimeMarkers, TheScenarioRunnerIsThisRuntime) {
    const Scenario s = corridor();
    const MarkersRunOutput out = runMarkersScenario(s);
    const auto& run = out.report["tasks"][0]["runs"][0];
    ASSERT_TRUE(run["reached"].get<bool>()) << run.dump();
    const unsigned seed = run["seed"].get<unsigned>();
    RuntimeConfig config = runtimeConfigFor(s);
    config.seed = seed;
    RobotRuntime rt(std::make_unique<SimBackend>(s, seed, CeilingCameraSpec{}, 0), config);
    rt.installMap<MarkersModality>(out.map);
    const MarkersTask& task = s.markers->tasks.front();
    ASSERT_FALSE(rt.checkCarry());
    sim(rt).place(task.from);
    std::string id;
    const Eigen::Vector2d goal(run["destination"][0].get<double>(),
                               run["destination"][1].get<double>());
    ASSERT_EQ(upload(rt, {task.name, run["global_map"].get<int>(), goal}, id), "");
    const double t0 = rt.time();
    ASSERT_FALSE(rt.startMission(id));
    const protocol::MissionEvent end = runMission(rt, id, 400000);
    ASSERT_EQ(end.state, protocol::MissionState::Done) << end.reason;
    const double duration = rt.time() - t0;
    EXPECT_DOUBLE_EQ(duration, run["duration_s"].get<double>());
    EXPECT_DOUBLE_EQ((sim(rt).truePose().t - task.to).norm(), run["final_error_m"].get<double>());
    const double periods = duration / config.dt;
    EXPECT_NEAR(periods, std::round(periods), 1e-6);
    const auto nav = rt.modality<MarkersModality>().navResult();
    ASSERT_TRUE(nav);
    EXPECT_EQ(nav->moves, run["moves"].get<int>());
    EXPECT_EQ(static_cast<int>(nav->estimates.size()), run["pose_estimates"].get<int>());
}

// A marker map installed from elsewhere takes missions; installing a map while a mission runs
// aborts that mission, says why, and leaves the robot idle and still.
TEST(RobotRuntimeMarkers, InstallingAMapAbortsTheRunningMission) {
    const Scenario s = corridor();
    auto learner = runtime(s);
    ASSERT_FALSE(learner->startLearning("markers"));
    learnPoints(*learner, s, {"O1", "O2"});
    std::string learnedId;
    ASSERT_FALSE(learner->stopLearning(learnedId));

    auto rt = runtime(s);
    EXPECT_FALSE(rt->modality<MarkersModality>().navResult()); // no mission yet
    rt->installMap<MarkersModality>(*learner->modality<MarkersModality>().map());
    EXPECT_EQ(rt->mapId(), learnedId); // the id is the map's content
    EXPECT_EQ(rt->modality(), "markers");
    const Pose2 o1 = s.markers->learn.observation_points.front().pose;
    std::string id;
    ASSERT_EQ(upload(*rt,
                     {"x", learner->modality<MarkersModality>().map()->global_maps.front().id,
                      o1.inverse() * Eigen::Vector2d(3.0, 0.0)},
                     id),
              "");
    sim(*rt).place(o1);
    ASSERT_FALSE(rt->startMission(id));
    EXPECT_EQ(runMission(*rt, id, 200).state, protocol::MissionState::Running);
    rt->installMap<MarkersModality>(*learner->modality<MarkersModality>().map());
    bool aborted = false;
    for (const auto& e : rt->takeEvents())
        if (const auto* m = std::get_if<protocol::MissionEvent>(&e))
            aborted |= m->id == id && m->state == protocol::MissionState::Aborted &&
                       m->reason == "the map was replaced";
    EXPECT_TRUE(aborted);
    EXPECT_EQ(rt->state(), RobotState::Idle);
    EXPECT_FALSE(rt->backend().walking());
    EXPECT_TRUE(rt->modality<MarkersModality>().navResult()); // the aborted mission's, kept
    EXPECT_EQ(rt->startMission(id)->code, "unknown-mission"); // missions went with the old map
}

// The humanoid walks with the step model of the wear entry it is built with.
TEST(RobotRuntimeMarkers, TheSimulatedHumanoidWalksWithItsWearEntry) {
    Scenario s = corridor();
    s.markers->robot.wear = {{"exact", 0.0, 0.0, 1.0, 0.0}, {"short", 0.0, 0.0, 0.5, 0.0}};
    for (size_t wear : {0u, 1u}) {
        SimBackend robot(s, 5, CeilingCameraSpec{}, wear);
        robot.place(Pose2(0.0, 0.0, 0.0));
        ASSERT_TRUE(robot.walk(0.0, 1.0));
        for (int i = 0; i < 1000 && robot.walking(); ++i)
            robot.drive(0.0, 0.0, 0.05);
        EXPECT_NEAR(robot.truePose().x(), wear == 0 ? 1.0 : 0.5, 1e-9) << "wear " << wear;
    }
    try {
        SimBackend robot(s, 5, CeilingCameraSpec{}, 2);
        ADD_FAILURE() << "wear entry 2 of 2 accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "the robot has 2 wear entries, not 3");
    }
}

TEST(RobotRuntimeMarkers, LearnStartRefusedWithoutAHeadCamera) {
    const Scenario s = loadScenario(WAYMARK_SOURCE_DIR "/tests/cli/data/tiny.scenario.json");
    auto rt = runtime(s);
    const auto r = rt->startLearning("markers");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->code, "unsupported");
    EXPECT_EQ(rt->state(), RobotState::Idle);
}

TEST(RobotRuntimeMarkers, TwoObservationPointsMakeOneGlobalMap) {
    const Scenario s = corridor();
    auto rt = runtime(s);
    ASSERT_FALSE(rt->startLearning("markers"));
    std::uint64_t ticket = 0;
    EXPECT_EQ(markCrossing(*rt, "C")->code, "bad-request");
    learnPoints(*rt, s, {"O1", "O2"});
    std::string mapId;
    ASSERT_FALSE(rt->stopLearning(mapId));
    EXPECT_EQ(mapId.size(), 64u);
    EXPECT_EQ(rt->mapId(), mapId);
    ASSERT_TRUE(rt->modality<MarkersModality>().map());
    EXPECT_FALSE(rt->modality<LightsModality>().map());
    const MarkerMap& map = *rt->modality<MarkersModality>().map();
    EXPECT_EQ(map.local_maps.size(), 2u);
    ASSERT_EQ(map.global_maps.size(), 1u);
    EXPECT_EQ(map.global_maps[0].observation_points.size(), 2u);
    // O2 stands 1.5 m ahead of O1, in O1's frame.
    const Pose2 o2 = map.global_maps[0].observation_points.at("O2");
    EXPECT_NEAR(o2.x(), 1.5, 0.1);
    EXPECT_NEAR(o2.y(), 0.0, 0.1);
    EXPECT_EQ(rt->state(), RobotState::Idle);
    EXPECT_EQ(markPoint(*rt, "O3", ticket)->code, "bad-state"); // not learning
}

// Head images go through the detector the config names, and by default that is the robot-frame
// one: a runtime whose detector may try no candidate learns no code where the default learns 2+.
TEST(RobotRuntimeMarkers, HeadImagesUseTheRobotFrameDetector) {
    EXPECT_EQ(RuntimeConfig{}.code_detector, CodeDetectorParams::forRobotFrames());
    EXPECT_FALSE(CodeDetectorParams::forRobotFrames() == CodeDetectorParams{});
    const Scenario s = corridor();
    RuntimeConfig blind = runtimeConfigFor(s);
    EXPECT_EQ(blind.code_detector, CodeDetectorParams::forRobotFrames());
    blind.code_detector.max_candidates = 0;
    RobotRuntime rt(std::make_unique<SimBackend>(s, s.seed), blind);
    ASSERT_FALSE(rt.startLearning("markers"));
    sim(rt).place(s.markers->learn.observation_points.at(0).pose);
    std::uint64_t ticket = 0;
    ASSERT_FALSE(markPoint(rt, "O1", ticket));
    const MarkOutcome o = waitMark(rt, ticket);
    EXPECT_TRUE(o.reply.codes.empty()) << protocol::toFields(o.reply).dump();
}

TEST(RobotRuntimeMarkers, AutomaticNamesAndEstopDuringASweep) {
    const Scenario s = corridor();
    auto rt = runtime(s);
    ASSERT_FALSE(rt->startLearning("markers"));
    sim(*rt).place(s.markers->learn.observation_points[0].pose);
    std::uint64_t ticket = 0;
    ASSERT_FALSE(markPoint(*rt, "", ticket));
    EXPECT_EQ(markPoint(*rt, "again", ticket)->code, "bad-state");
    std::string mapId;
    EXPECT_EQ(rt->stopLearning(mapId)->code, "bad-state"); // wait for the sweep
    const MarkOutcome o = waitMark(*rt, ticket);
    EXPECT_EQ(o.reply.observation_point, "P1");
    ASSERT_FALSE(markPoint(*rt, "", ticket));
    for (int i = 0; i < 10; ++i)
        rt->tick();
    rt->estop();
    const auto outcomes = rt->takeMarkOutcomes();
    ASSERT_EQ(outcomes.size(), 1u);
    ASSERT_TRUE(outcomes[0].error);
    EXPECT_EQ(outcomes[0].error->code, "bad-state");
    EXPECT_EQ(rt->state(), RobotState::Stopped);
    EXPECT_FALSE(rt->modality<MarkersModality>().map()); // learning abandoned
}

TEST(RobotRuntimeMarkers, MissionsNamingAnUnknownGlobalMapAreRefusedWhole) {
    const Scenario s = corridor();
    auto rt = runtime(s);
    std::string id;
    EXPECT_EQ(upload(*rt, {"x", 0, {1.0, 0.0}}, id), "no-map");
    ASSERT_FALSE(rt->startLearning("markers"));
    learnPoints(*rt, s, {"O1"});
    std::string mapId;
    ASSERT_FALSE(rt->stopLearning(mapId));
    const int known = rt->modality<MarkersModality>().map()->global_maps.front().id;
    EXPECT_EQ(upload(*rt, {"x", known + 7, {1.0, 0.0}}, id), "map-mismatch");
    EXPECT_TRUE(id.empty());
    const std::string bad =
        R"({"format":"waymark-marker-mission","version":1,"global_map":0,"destination":[1]})";
    const auto r = rt->uploadMission(bad, sha256Hex(bad), id);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->code, "bad-mission");
    EXPECT_NE(r->message.find("/destination"), std::string::npos) << r->message;
    EXPECT_EQ(rt->startMission("m1")->code, "unknown-mission"); // nothing was stored
    EXPECT_EQ(upload(*rt, {"x", known, {1.0, 0.0}}, id), "");
    EXPECT_EQ(id, "m1");
}

TEST(RobotRuntimeMarkers, DestinationMissionReachesTheGoal) {
    const Scenario s = corridor();
    auto rt = runtime(s);
    ASSERT_FALSE(rt->startLearning("markers"));
    learnPoints(*rt, s, {"O1", "O2", "O3", "O4"});
    std::string mapId;
    ASSERT_FALSE(rt->stopLearning(mapId));
    ASSERT_EQ(rt->modality<MarkersModality>().map()->global_maps.size(), 1u);
    const GlobalMap& g = rt->modality<MarkersModality>().map()->global_maps.front();
    // The global map's frame is O1's (the first local map): carry the world goal into it the
    // way an operator clicks the destination on the map beside the codes.
    const MarkersTask& task = s.markers->tasks.front();
    const Pose2 o1 = s.markers->learn.observation_points.front().pose;
    const Eigen::Vector2d goal = o1.inverse() * task.to;
    std::string id;
    ASSERT_EQ(upload(*rt, {"corridor", g.id, goal}, id), "");
    sim(*rt).place(task.from);
    ASSERT_FALSE(rt->startMission(id));
    EXPECT_EQ(rt->state(), RobotState::Navigating);
    bool paused = false;
    std::string end;
    for (int i = 0; i < 200000 && end.empty(); ++i) {
        rt->tick();
        // Pause once mid-way: the move under way ends, then nothing happens until resume.
        if (!paused && rt->telemetry().step == 3) {
            ASSERT_FALSE(rt->pause());
            for (int k = 0; k < 400; ++k)
                rt->tick();
            const Pose2 held = rt->backend().simulation()->truePose();
            for (int k = 0; k < 200; ++k)
                rt->tick();
            EXPECT_LT((rt->backend().simulation()->truePose().t - held.t).norm(), 1e-9);
            ASSERT_FALSE(rt->resume());
            paused = true;
        }
        for (const auto& e : rt->takeEvents())
            if (const auto* m = std::get_if<protocol::MissionEvent>(&e);
                m && m->state != protocol::MissionState::Running)
                end = std::string(protocol::toString(m->state));
    }
    EXPECT_TRUE(paused);
    ASSERT_EQ(end, "done");
    EXPECT_EQ(rt->state(), RobotState::Idle);
    const double err = (rt->backend().simulation()->truePose().t - task.to).norm();
    // Done means the estimate within arrival_tolerance_m (0.1 m) of the goal; the truth is
    // that plus the localisation error.
    EXPECT_LT(err, 0.15) << "true final position " << rt->backend().simulation()->truePose().x()
                         << ", " << rt->backend().simulation()->truePose().y();
    // Telemetry reports the marker pose in the global map: near the goal there.
    EXPECT_LE((rt->telemetry().pose.t - goal).norm(), MarkerNavParams{}.arrival_tolerance_m + 1e-9);
    EXPECT_GT(rt->corrections(), 2);
}
