// The runtime's modality seam: a third modality plugs in with addModality and is learned,
// mapped and navigated through the same commands as lights and markers, which the runtime
// never names.
#include "base/sha256.hpp"
#include "robot/lights_modality.hpp"
#include "robot/markers_modality.hpp"
#include "robot/robot_runtime.hpp"
#include "sim/scenario.hpp"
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

// As small as a modality can be: learning counts crossing marks, the map is that count, and a
// mission {"format": "counting-mission", "ticks": N} drives straight on for N control periods.
class CountingModality final : public Modality {
  public:
    explicit CountingModality(const ModalityHost& host) : host_(host) {}
    std::string_view name() const override { return "counting"; }
    void startLearning(std::string_view) override { marks_ = 0, learnTicks = 0; }
    CommandResult mark(const protocol::LearnMark& request, std::uint64_t& ticket) override {
        if (!request.crossing)
            return CommandError{"bad-request", "counting marks need a crossing"};
        ticket = 0;
        ++marks_;
        return std::nullopt;
    }
    void tickLearning() override { ++learnTicks; }
    CommandResult stopLearning(std::string& mapId) override {
        if (marks_ == 0)
            return CommandError{"learning-failed", "nothing counted"};
        mapId = mapId_ = "count-" + std::to_string(marks_);
        missions_.clear();
        return std::nullopt;
    }
    void abandonLearning() override { marks_ = 0; }
    std::string mapId() const override { return mapId_; }
    std::optional<protocol::MapGetReply> mapReply() const override {
        if (mapId_.empty())
            return std::nullopt;
        return protocol::MapGetReply{nlohmann::ordered_json{{"map_id", mapId_}}, nullptr, nullptr};
    }
    void clearMap() override {
        mapId_.clear();
        missions_.clear();
        ++cleared;
    }
    bool readsMission(const nlohmann::ordered_json& doc) const override {
        return doc.is_object() && doc.value("format", "") == "counting-mission";
    }
    CommandResult uploadMission(const nlohmann::ordered_json& doc, const std::string& id) override {
        if (mapId_.empty())
            return CommandError{"no-map", "nothing counted yet"};
        missions_[id] = doc.value("ticks", 0);
        return std::nullopt;
    }
    bool hasMission(const std::string& id) const override { return missions_.count(id) > 0; }
    void dropMission(const std::string& id) override { missions_.erase(id); }
    CommandResult startMission(const std::string& id) override {
        left_ = missions_.at(id);
        driven_ = 0;
        return std::nullopt;
    }
    std::pair<double, double> control() override { return {0.2, 0.0}; }
    std::optional<MissionEnd> tickNavigating() override {
        ++driven_;
        ++host_.corrections;
        if (driven_ >= left_)
            return MissionEnd{protocol::MissionState::Done, ""};
        return std::nullopt;
    }
    void endMission() override { left_ = 0; }
    void fillTelemetry(Telemetry& t, bool) const override { t.step = size_t(driven_); }

    int learnTicks = 0, cleared = 0;

  private:
    ModalityHost host_;
    int marks_ = 0, left_ = 0, driven_ = 0;
    std::string mapId_;
    std::map<std::string, int> missions_;
};

std::string sha(const std::string& text) {
    return sha256Hex(text);
}

} // namespace

TEST(ModalitySeam, AModalityNameIsTakenOnce) {
    // learn.start and modality<M>() find modalities by name: a second "lights" is refused, the
    // runtime keeps the first, and a factory that makes nothing is refused too.
    const Scenario s = loadScenario(WAYMARK_SOURCE_DIR "/tests/cli/data/tiny.scenario.json");
    RobotRuntime rt(std::make_unique<SimBackend>(s, s.seed));
    try {
        rt.addModality(
            [](const ModalityHost& host) { return std::make_unique<LightsModality>(host); });
        FAIL() << "a second lights modality was added";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()),
                  "addModality: a modality named \"lights\" is already there");
    }
    EXPECT_THROW(rt.addModality([](const ModalityHost&) { return std::unique_ptr<Modality>(); }),
                 std::invalid_argument);
    EXPECT_EQ(&rt.modality<LightsModality>(), rt.findModality("lights"));
    EXPECT_EQ(rt.startLearning("sonar")->message,
              "modality \"sonar\" is not supported (lights, markers, topo)");
}

TEST(ModalitySeam, AThirdModalityIsLearnedMappedAndNavigatedThroughTheRuntime) {
    const Scenario s = loadScenario(WAYMARK_SOURCE_DIR "/tests/cli/data/tiny.scenario.json");
    RobotRuntime rt(std::make_unique<SimBackend>(s, s.seed));
    CountingModality* counting = nullptr;
    rt.addModality([&](const ModalityHost& host) {
        auto m = std::make_unique<CountingModality>(host);
        counting = m.get();
        return m;
    });
    const auto unknown = rt.startLearning("sonar");
    ASSERT_TRUE(unknown);
    EXPECT_EQ(unknown->message,
              "modality \"sonar\" is not supported (lights, markers, topo, counting)");
    // The topological modality is plugged in the same way; this robot has no depth camera.
    const auto topo = rt.startLearning("topo");
    ASSERT_TRUE(topo);
    EXPECT_EQ(topo->message, "topological learning needs a depth camera; this robot has none");
    // A mode the modality does not learn in is refused by name, before anything starts.
    const auto mode = rt.startLearning("lights", "auto");
    ASSERT_TRUE(mode);
    EXPECT_EQ(mode->code, "bad-request");
    EXPECT_EQ(mode->message, "lights learns in mode \"supervised\", not \"auto\"");
    EXPECT_EQ(rt.startLearning("topo", "supervised")->message,
              "topo learns in mode \"auto\", not \"supervised\"");

    // Learning: the runtime hands marks and ticks to the modality it selected by name.
    ASSERT_FALSE(rt.startLearning("counting"));
    EXPECT_EQ(rt.modality(), "counting");
    std::uint64_t ticket = 7;
    EXPECT_EQ(markPoint(rt, "O1", ticket)->code, "bad-request"); // its own refusal
    EXPECT_EQ(ticket, 7u);                                       // left alone
    ASSERT_FALSE(markCrossing(rt, "A"));
    ASSERT_FALSE(markCrossing(rt, "B"));
    for (int i = 0; i < 5; ++i)
        rt.tick();
    EXPECT_EQ(counting->learnTicks, 5);
    std::string mapId;
    ASSERT_FALSE(rt.stopLearning(mapId));
    EXPECT_EQ(mapId, "count-2");
    EXPECT_EQ(rt.mapId(), "count-2");
    EXPECT_EQ(rt.modality(), "counting");
    // map.get sends the current map's modality's own document.
    ASSERT_TRUE(rt.mapReply());
    EXPECT_EQ(rt.mapReply()->map, (nlohmann::ordered_json{{"map_id", "count-2"}}));
    EXPECT_EQ(rt.state(), RobotState::Idle);

    // Missions go to the modality whose format they claim; a lights mission finds no lights map.
    const std::string lightsMission =
        R"({"format":"waymark-mission","version":1,"map_id":"x","steps":[)"
        R"({"kind":"segment","from":[0,0],"to":[1,0]}]})";
    std::string id;
    EXPECT_EQ(rt.uploadMission(lightsMission, sha(lightsMission), id)->code, "no-map");
    const std::string mission = R"({"format":"counting-mission","ticks":20})";
    ASSERT_FALSE(rt.uploadMission(mission, sha(mission), id));
    EXPECT_EQ(id, "m1");
    const Pose2 before = rt.backend().simulation()->truePose();
    rt.takeEvents();
    ASSERT_FALSE(rt.startMission("m1"));
    EXPECT_EQ(rt.state(), RobotState::Navigating);
    for (int i = 0; i < 40 && rt.state() == RobotState::Navigating; ++i)
        rt.tick();
    EXPECT_EQ(rt.state(), RobotState::Idle);
    EXPECT_EQ(rt.telemetry().step, 20u);
    EXPECT_EQ(rt.corrections(), 20);
    // 20 periods of 0.05 s at 0.2 m/s, the modality's own control.
    EXPECT_NEAR((rt.backend().simulation()->truePose().t - before.t).norm(), 0.2, 0.02);
    std::vector<protocol::MissionState> states;
    for (const auto& e : rt.takeEvents())
        if (const auto* m = std::get_if<protocol::MissionEvent>(&e))
            states.push_back(m->state);
    EXPECT_EQ(states, (std::vector<protocol::MissionState>{protocol::MissionState::Running,
                                                           protocol::MissionState::Done}));

    // One current map: a lights map installed drops the counting map and its missions.
    RobotMap lights;
    lights.map_id = "lights-map";
    const int clearedBefore = counting->cleared;
    rt.installMap<LightsModality>(lights);
    EXPECT_EQ(counting->cleared, clearedBefore + 1);
    EXPECT_EQ(rt.mapId(), "lights-map");
    EXPECT_EQ(rt.modality(), "lights");
    EXPECT_EQ(rt.mapReply()->map.at("format"), "waymark-robot-map"); // the lights map now
    EXPECT_EQ(rt.startMission("m1")->code, "unknown-mission");
}
