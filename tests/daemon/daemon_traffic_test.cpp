// Everything a real waymarkd sends, read with the protocol's own parser: over whole sessions of
// each modality (learning, map download, missions, refused requests, telemetry), every frame
// parses as a reply or a known event, and serialising what was parsed gives back the frame's
// bytes. Typed events (telemetry, mission, log) are rebuilt from their types, so a field the
// daemon added by hand would be lost and fail the comparison; a learn event is rebuilt from
// its state's payload type (an unknown state, or a field beside the payload, fails); the
// replies the test asks for itself are re-encoded through their typed form.
#include "base/sha256.hpp"
#include "daemon_child.hpp"
#include "protocol/learn_events.hpp"
#include "remote_scenario.hpp"
#include "robot_client.hpp"
#include "sim/scenario.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace waymark {
namespace {

namespace p = protocol;

// The frames a client received, checked one by one.
struct Traffic {
    std::vector<std::string> payloads;
    void attach(cli::RobotClient& c) {
        c.observePayloads([this](const std::string& payload) { payloads.push_back(payload); });
    }
};

// Returns the text the protocol writes for `message`.
std::string reserialize(const p::ServerMessageParse& message) {
    if (const auto* r = std::get_if<p::Reply>(&message)) {
        if (r->ok)
            return p::makeReply(r->re.value_or(-1), r->fields);
        return p::makeError(r->re, r->error->code, r->error->message);
    }
    return p::serializeEvent(std::get<p::Event>(message));
}

// Returns `e` rebuilt from the payload type of its state (docs/protocol.md), or an event with
// state "unknown" when its state has none: what a client reading it with the protocol's types
// sees of it.
p::LearnEvent rebuiltFromPayload(const p::LearnEvent& e) {
    if (const auto x = p::learnedLight(e))
        return p::learnEvent(*x);
    if (const auto x = p::learnedJunction(e))
        return p::learnEvent(*x);
    if (const auto x = p::markersExplored(e))
        return p::learnEvent(*x);
    if (const auto x = p::learnedObservationPoint(e))
        return p::learnEvent(*x);
    for (const std::string_view bare :
         {p::kLearnTourDone, p::kLearnExplored, p::kLearnExplorationLimit})
        if (e.state == bare)
            return p::learnEvent(bare);
    return p::LearnEvent{"unknown", {}};
}

// Checks every payload of `traffic` and returns how many of each wire type there were.
std::map<std::string, int> checkAll(const Traffic& traffic) {
    std::map<std::string, int> kinds;
    for (const std::string& payload : traffic.payloads) {
        const p::ServerMessageParse parsed = p::parseServerMessage(payload);
        if (const auto* e = std::get_if<p::ProtocolError>(&parsed)) {
            ADD_FAILURE() << e->code << ": " << e->message << "\n  in " << payload;
            continue;
        }
        EXPECT_EQ(reserialize(parsed), payload);
        if (const auto* event = std::get_if<p::Event>(&parsed)) {
            ++kinds[std::string(p::eventType(*event))];
            if (const auto* learn = std::get_if<p::LearnEvent>(event)) {
                ++kinds["learn:" + learn->state];
                EXPECT_EQ(rebuiltFromPayload(*learn), *learn) << payload;
            }
        } else {
            ++kinds[std::get<p::Reply>(parsed).ok ? "reply" : "error"];
        }
    }
    return kinds;
}

// Returns `reply` re-encoded through its typed form equals its fields.
template <class Typed>
void expectTyped(const p::Reply& reply, Typed (*parse)(const nlohmann::ordered_json&)) {
    EXPECT_EQ(p::toFields(parse(reply.fields)), reply.fields) << reply.fields.dump();
}

std::string source(const std::string& path) {
    return std::string(WAYMARK_SOURCE_DIR) + "/" + path;
}

// Expects `request` to be refused with `code`.
void expectRefused(cli::RobotClient& c, const p::RequestBody& request, const std::string& code) {
    try {
        c.request(request);
        ADD_FAILURE() << p::requestType(request) << " was accepted";
    } catch (const cli::RobotError& e) {
        EXPECT_EQ(e.code, code) << e.what();
    }
}

TEST(DaemonTraffic, ALightsSessionIsAllProtocolTypes) {
    const std::string scenarioPath = source("tests/cli/data/tiny.scenario.json");
    test_support::DaemonChild daemon(WAYMARKD_PATH, scenarioPath, 200);
    ASSERT_FALSE(daemon.address().empty()) << "waymarkd did not start";
    Traffic traffic;
    cli::RobotClient c(daemon.address());
    traffic.attach(c);
    // The whole operator's session the CLI drives: learn, map.get, sim.place, pose.set, the
    // missions with telemetry.
    const ScenarioOutcome out = cli::runScenarioOnRobot(loadScenario(scenarioPath), c, {});
    ASSERT_FALSE(out.routes.empty());
    expectTyped(c.request(p::StatusRequest{}), &p::parseStatusReply);
    expectTyped(c.request(p::MapGet{}), &p::parseMapGetReply);
    expectRefused(c, p::MissionStart{"no-such-mission"}, "unknown-mission");
    expectRefused(c, p::LearnMark{std::string("C"), std::nullopt}, "bad-state");
    const std::string bad = R"({"format":"waymark-mission","version":1})";
    expectRefused(c, p::MissionUpload{bad, sha256Hex(bad)}, "bad-mission");
    c.request(p::TelemetrySubscribe{20});
    c.waitEvent([](const p::Event& e) { return std::holds_alternative<p::TelemetryEvent>(e); });
    const auto kinds = checkAll(traffic);
    EXPECT_GT(kinds.at("learn:light"), 3);
    EXPECT_EQ(kinds.at("learn:tour-done"), 1);
    EXPECT_GT(kinds.at("event.telemetry"), 0);
    EXPECT_GE(kinds.at("event.mission"), 2);
    EXPECT_GE(kinds.at("error"), 3);
    EXPECT_GT(kinds.at("reply"), 8);
}

TEST(DaemonTraffic, AMarkersSessionIsAllProtocolTypes) {
    const std::string scenarioPath =
        source("tests/data/markers_scenarios/corridor-mini.scenario.json");
    test_support::DaemonChild daemon(WAYMARKD_PATH, scenarioPath, 200);
    ASSERT_FALSE(daemon.address().empty()) << "waymarkd did not start";
    Traffic traffic;
    cli::RobotClient c(daemon.address());
    traffic.attach(c);
    expectTyped(c.request(p::Hello{p::kProtocolVersion, "traffic", p::Role::Controller, {}}),
                &p::parseHelloReply);
    c.request(p::LearnStart{"markers", {}});
    c.request(p::SimPlace{1.0, 0.0, 0.0});
    expectTyped(c.request(p::LearnMark{std::nullopt, std::string("O1")}), &p::parseLearnMarkReply);
    c.waitEvent([](const p::Event& e) {
        const auto* l = std::get_if<p::LearnEvent>(&e);
        return l && p::learnedObservationPoint(*l);
    });
    expectTyped(c.request(p::LearnStop{}), &p::parseLearnStopReply);
    expectTyped(c.request(p::MapGet{}), &p::parseMapGetReply);
    expectTyped(c.request(p::StatusRequest{}), &p::parseStatusReply);
    const auto kinds = checkAll(traffic);
    EXPECT_EQ(kinds.at("learn:observation-point"), 1);
    EXPECT_GT(kinds.at("event.log"), 0);
}

TEST(DaemonTraffic, ATopologicalSessionIsAllProtocolTypes) {
    const std::string scenarioPath = source("resources/scenarios/topo-loop.scenario.json");
    test_support::DaemonChild daemon(WAYMARKD_PATH, scenarioPath, 40);
    ASSERT_FALSE(daemon.address().empty()) << "waymarkd did not start";
    Traffic traffic;
    cli::RobotClient c(daemon.address());
    traffic.attach(c);
    c.request(p::Hello{p::kProtocolVersion, "traffic", p::Role::Controller, {}});
    c.request(p::TelemetrySubscribe{20});
    c.request(p::LearnStart{"topo", {}});
    c.waitEvent([](const p::Event& e) {
        const auto* l = std::get_if<p::LearnEvent>(&e);
        return l && (l->state == p::kLearnExplored || l->state == p::kLearnExplorationLimit);
    });
    const std::string mapId = p::parseLearnStopReply(c.request(p::LearnStop{}).fields).map_id;
    expectTyped(c.request(p::MapGet{}), &p::parseMapGetReply);
    const std::string mission =
        R"({"format":"waymark-topo-mission","version":1,"map_id":")" + mapId + R"("})";
    const p::Reply up = c.request(p::MissionUpload{mission, sha256Hex(mission)});
    expectTyped(up, &p::parseMissionUploadReply);
    const std::string id = p::parseMissionUploadReply(up.fields).mission_id;
    expectTyped(c.request(p::MissionGet{id}), &p::parseMissionGetReply);
    c.request(p::MissionStart{id});
    c.waitEvent([&](const p::Event& e) {
        const auto* m = std::get_if<p::MissionEvent>(&e);
        return m && m->id == id && m->state != p::MissionState::Running;
    });
    const auto kinds = checkAll(traffic);
    EXPECT_GT(kinds.at("learn:junction"), 2);
    EXPECT_GT(kinds.at("event.telemetry"), 0);
    EXPECT_GE(kinds.at("event.mission"), 2);
}

} // namespace
} // namespace waymark
