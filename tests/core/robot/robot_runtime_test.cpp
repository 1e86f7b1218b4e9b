#include "base/sha256.hpp"
#include "protocol/messages.hpp"
#include "robot/lights_modality.hpp"
#include "robot/markers_modality.hpp"
#include "robot/robot_runtime.hpp"
#include "sim/scenario.hpp"
#include "sim/sim_backend.hpp"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

Scenario tiny() {
    return loadScenario(WAYMARK_SOURCE_DIR "/tests/cli/data/tiny.scenario.json");
}

std::unique_ptr<RobotRuntime> runtime(const Scenario& s) {
    return std::make_unique<RobotRuntime>(std::make_unique<SimBackend>(s, s.seed), RuntimeConfig{});
}

void ticks(RobotRuntime& rt, double seconds) {
    for (int i = 0; i < static_cast<int>(seconds / 0.05); ++i)
        rt.tick();
}

// Learns the tiny tour; returns the map id.
std::string learn(RobotRuntime& rt, const Scenario& s) {
    EXPECT_FALSE(rt.startLearning("lights"));
    EXPECT_FALSE(rt.startTour(s.learn.tour));
    for (int i = 0; i < 100000 && rt.tourRunning(); ++i)
        rt.tick();
    ticks(rt, 0.5);
    std::string id;
    EXPECT_FALSE(rt.stopLearning(id));
    return id;
}

// A mission from the robot's estimate 6 m back along the corridor it came down.
std::string mission(RobotRuntime& rt, std::string mapId, double dx = 0.0) {
    const Pose2 p = rt.telemetry().pose;
    const Eigen::Vector2d to = p * Eigen::Vector2d(-6.0, 0.0);
    Mission m;
    m.map_id = std::move(mapId);
    m.steps.push_back(SegmentStep{p.t + Eigen::Vector2d(dx, 0), to, 0, {}});
    return missionToJson(m).dump();
}

// Learns the tiny tour, uploads the mission back along its last corridor and starts it;
// returns the mission id (empty, with a test failure, when a step is refused).
std::string startedMission(RobotRuntime& rt, const Scenario& s) {
    const std::string text = mission(rt, learn(rt, s));
    std::string id;
    if (const auto e = rt.uploadMission(text, sha256Hex(text), id)) {
        ADD_FAILURE() << "upload refused: " << e->message;
        return "";
    }
    if (const auto e = rt.startMission(id)) {
        ADD_FAILURE() << "start refused: " << e->message;
        return "";
    }
    return id;
}

} // namespace

TEST(RobotRuntime, TeleopWatchdogStopsTheRobot) {
    const Scenario s = tiny();
    auto rt = runtime(s);
    ASSERT_FALSE(rt->startLearning("lights"));
    ASSERT_FALSE(rt->teleop(0.3, 0.0));
    ticks(*rt, 0.3);
    EXPECT_DOUBLE_EQ(rt->telemetry().v, 0.3); // still obeying within 0.5 s
    ticks(*rt, 0.4);
    EXPECT_DOUBLE_EQ(rt->telemetry().v, 0.0); // no teleop for 0.5 s: stopped
    const Pose2 before = rt->backend().simulation()->truePose();
    ticks(*rt, 1.0);
    EXPECT_LT((rt->backend().simulation()->truePose().t - before.t).norm(), 1e-9);
}

TEST(RobotRuntime, MissionsAreAcceptedWholeOrNotAtAll) {
    const Scenario s = tiny();
    auto rt = runtime(s);
    std::string id;
    EXPECT_EQ(rt->uploadMission("{}", sha256Hex("{}"), id)->code, "bad-mission");
    const std::string mapId = learn(*rt, s);
    const std::string text = mission(*rt, mapId);
    EXPECT_EQ(rt->uploadMission(text, sha256Hex(text + " "), id)->code, "checksum");
    const std::string other = mission(*rt, std::string(64, 'a'));
    EXPECT_EQ(rt->uploadMission(other, sha256Hex(other), id)->code, "map-mismatch");
    const std::string truncated = text.substr(0, text.size() / 2);
    const auto bad = rt->uploadMission(truncated, sha256Hex(truncated), id);
    ASSERT_TRUE(bad);
    EXPECT_EQ(bad->code, "bad-mission");
    EXPECT_NE(bad->message.find("mission_json"), std::string::npos);
    EXPECT_TRUE(id.empty());
    EXPECT_EQ(rt->startMission("m1")->code, "unknown-mission"); // nothing was stored
    ASSERT_FALSE(rt->uploadMission(text, sha256Hex(text), id));
    EXPECT_EQ(id, "m1");
    const std::string far = mission(*rt, mapId, 5.0);
    std::string farId;
    ASSERT_FALSE(rt->uploadMission(far, sha256Hex(far), farId));
    EXPECT_EQ(rt->startMission(farId)->code, "not-at-start");
    EXPECT_EQ(rt->state(), RobotState::Idle);
}

// Missions sent back to back for hours must not grow the robot: it keeps the last
// max_stored_missions, never the running one.
TEST(RobotRuntime, KeepsTheLastMissionsButTheRunningOne) {
    const Scenario s = tiny();
    RuntimeConfig config;
    config.max_stored_missions = 3;
    RobotRuntime rt(std::make_unique<SimBackend>(s, s.seed), config);
    const std::string text = mission(rt, learn(rt, s));
    std::string id;
    ASSERT_FALSE(rt.uploadMission(text, sha256Hex(text), id));
    ASSERT_FALSE(rt.startMission(id)); // m1 runs
    for (int k = 0; k < 4; ++k)
        ASSERT_FALSE(rt.uploadMission(text, sha256Hex(text), id));
    EXPECT_EQ(id, "m5");
    // Three kept: the running m1, which is never dropped, and the newest two.
    EXPECT_EQ(rt.missionIds(), (std::vector<std::string>{"m1", "m4", "m5"}));
    std::string back;
    EXPECT_EQ(rt.missionText("m2", back)->code, "unknown-mission");
}

TEST(RobotRuntime, PauseResumeAbortAndEstop) {
    const Scenario s = tiny();
    auto rt = runtime(s);
    const std::string id = startedMission(*rt, s);
    ASSERT_FALSE(id.empty());
    EXPECT_EQ(rt->state(), RobotState::Navigating);
    ticks(*rt, 8.0); // turn round and drive a little
    ASSERT_FALSE(rt->pause());
    ticks(*rt, 0.1);
    const Pose2 paused = rt->backend().simulation()->truePose();
    ticks(*rt, 2.0);
    EXPECT_LT((rt->backend().simulation()->truePose().t - paused.t).norm(), 1e-9);
    EXPECT_EQ(rt->pause()->code, "bad-state");
    ASSERT_FALSE(rt->resume());
    ticks(*rt, 2.0);
    EXPECT_GT((rt->backend().simulation()->truePose().t - paused.t).norm(), 0.1);
    ASSERT_FALSE(rt->abort());
    EXPECT_EQ(rt->state(), RobotState::Idle);
    EXPECT_TRUE(rt->telemetry().mission_id.empty()); // no mission runs any more
    bool aborted = false;
    for (const auto& e : rt->takeEvents())
        if (const auto* m = std::get_if<protocol::MissionEvent>(&e))
            aborted = aborted || m->state == protocol::MissionState::Aborted;
    EXPECT_TRUE(aborted);
    rt->estop();
    EXPECT_EQ(rt->state(), RobotState::Stopped);
    ticks(*rt, 1.0);
    EXPECT_DOUBLE_EQ(rt->telemetry().v, 0.0);
}

TEST(RobotRuntime, ControllerLossStopsAMovingRobot) {
    const Scenario s = tiny();
    auto rt = runtime(s);
    const std::string id = startedMission(*rt, s);
    ASSERT_FALSE(id.empty());
    ticks(*rt, 8.0);
    rt->controllerLost();
    EXPECT_EQ(rt->state(), RobotState::Stopped);
    const Pose2 at = rt->backend().simulation()->truePose();
    ticks(*rt, 2.0);
    EXPECT_LT((rt->backend().simulation()->truePose().t - at.t).norm(), 1e-9);
}

TEST(RobotRuntime, PoseErrorOnlyAgainstAnInstalledMapOutsideLearning) {
    const Scenario s = tiny();
    auto rt = runtime(s);
    EXPECT_FALSE(rt->telemetry().pose_error_m); // no map yet
    learn(*rt, s);
    // Just after the tour the estimate sits near the last record, whose world light the
    // simulator knows: the error is the odometry's local error, a few centimetres.
    const auto e = rt->telemetry().pose_error_m;
    ASSERT_TRUE(e.has_value());
    EXPECT_LT(*e, 0.3);
    // Learning again: the map being learned is the estimate itself, no error to show.
    ASSERT_FALSE(rt->startLearning("lights"));
    EXPECT_FALSE(rt->telemetry().pose_error_m);
}

namespace {

// The smallest robot that is not a simulation: a base standing still under a dark ceiling, as
// a hardware backend would report it (docs/robot-backends.md).
class StandingBase : public RobotBackend {
  public:
    void drive(double, double, double dt) override { t_ += dt; }
    double time() const override { return t_; }
    Pose2 odometry() const override { return {}; }
    CeilingImage captureCeiling() override {
        return {t_, cv::Mat(camera_.height, camera_.width, CV_8UC1, cv::Scalar(20))};
    }
    const CameraIntrinsics& camera() const override { return camera_; }

  private:
    double t_ = 0.0;
    CameraIntrinsics camera_;
};

} // namespace

// Issue "same input, same answer": `not-simulated` was documented but never exercised. A real
// robot learns by being driven; a scripted tour is the simulator's, and is refused whole: the
// robot goes on learning, nothing moves.
TEST(RobotRuntime, ATourOnARealRobotIsRefusedAsNotSimulated) {
    RobotRuntime rt(std::make_unique<StandingBase>(), RuntimeConfig{});
    ASSERT_FALSE(rt.startLearning("lights"));
    const CommandResult r = rt.startTour({"A", "B"});
    ASSERT_TRUE(r);
    EXPECT_EQ(r->code, "not-simulated");
    EXPECT_EQ(r->message, "learn.tour needs a simulated robot");
    EXPECT_FALSE(rt.tourRunning());
    EXPECT_EQ(rt.telemetry().state, RobotState::Learning);
    // Refused before learning, it is the state that is wrong, not the robot.
    RobotRuntime idle(std::make_unique<StandingBase>(), RuntimeConfig{});
    EXPECT_EQ(idle.startTour({"A", "B"})->code, "bad-state");
}

TEST(RobotRuntime, EveryEventItSendsParsesBackWithTheProtocolsParser) {
    // The runtime's events are the protocol's types and the daemon sends them through
    // serializeEvent only: over a learned tour and a mission driven to its end, each event
    // read back by parseServerMessage (what the studio and the CLI use) is the event sent.
    const Scenario s = tiny();
    auto rt = runtime(s);
    const std::string id = startedMission(*rt, s);
    ASSERT_FALSE(id.empty());
    for (int i = 0; i < 20000 && rt->state() == RobotState::Navigating; ++i)
        rt->tick();
    std::vector<protocol::Event> sent = rt->takeEvents();
    std::map<std::string, int> kinds;
    for (const auto& e : sent) {
        const protocol::ServerMessageParse back =
            protocol::parseServerMessage(protocol::serializeEvent(e));
        const auto* event = std::get_if<protocol::Event>(&back);
        ASSERT_NE(event, nullptr) << protocol::serializeEvent(e);
        EXPECT_EQ(*event, e) << protocol::serializeEvent(e);
        ++kinds[std::string(protocol::eventType(e))];
    }
    EXPECT_GT(kinds["event.learn"], 0); // the tour's end
    EXPECT_GT(kinds["event.log"], 0);
    EXPECT_GE(kinds["event.mission"], 2); // running, then its end
    const auto* last = std::get_if<protocol::MissionEvent>(&sent.back());
    for (auto it = sent.rbegin(); !last && it != sent.rend(); ++it)
        last = std::get_if<protocol::MissionEvent>(&*it);
    ASSERT_NE(last, nullptr);
    EXPECT_EQ(last->id, id);
    EXPECT_NE(last->state, protocol::MissionState::Running);
}

// While a lights map is learned, every light passed is announced (event.learn "light") under
// the id it gets in the learned map, near that record (the robot's position when it saw the
// light nearest the image centre: within the camera's view of the record), with the crossing
// labels the map ends up with.
TEST(RobotRuntime, LearningAnnouncesEachLightOfTheMapAsItIsPassed) {
    const Scenario s = tiny();
    auto rt = runtime(s);
    ASSERT_FALSE(rt->startLearning("lights"));
    ASSERT_FALSE(rt->startTour(s.learn.tour));
    std::map<std::string, protocol::LearnEvent> announced; // the latest per id
    std::vector<std::string> order;
    size_t beforeTheEnd = 0;
    auto collect = [&] {
        for (const auto& e : rt->takeEvents())
            if (const auto* l = std::get_if<protocol::LearnEvent>(&e); l && l->state == "light") {
                const std::string id = l->details.at("id").get<std::string>();
                if (!announced.count(id))
                    order.push_back(id);
                announced[id] = *l;
            }
    };
    for (int i = 0; i < 100000 && rt->tourRunning(); ++i) {
        rt->tick();
        collect();
    }
    beforeTheEnd = announced.size();
    ticks(*rt, 0.5);
    collect();
    std::string mapId;
    ASSERT_FALSE(rt->stopLearning(mapId));
    const RobotMap& map = *rt->modality<LightsModality>().map();
    ASSERT_GE(map.lights.size(), 4u);
    // All but the light under the robot at the end were announced while the tour still ran.
    EXPECT_GE(beforeTheEnd + 1, map.lights.size());
    for (size_t i = 0; i < order.size(); ++i)
        EXPECT_EQ(order[i], "l" + std::to_string(i + 1)); // in the map's order
    for (const auto& l : map.lights) {
        if (!announced.count(l.id)) {
            EXPECT_EQ(l.id, map.lights.back().id) << "only the last light may be unannounced";
            continue;
        }
        const auto& f = announced.at(l.id).details;
        const Eigen::Vector2d at(f.at("x").get<double>(), f.at("y").get<double>());
        EXPECT_LT((at - l.pose.t).norm(), 1.5) << l.id;
        EXPECT_EQ(f.contains("crossing") ? std::optional(f.at("crossing").get<std::string>())
                                         : std::nullopt,
                  l.crossing)
            << l.id;
    }
}
