#include "base/input_error.hpp"
#include "base/sha256.hpp"
#include "protocol/error_codes.hpp"
#include "protocol/messages.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace waymark::protocol {
namespace {

using Json = nlohmann::ordered_json;

Request parseOk(const std::string& payload) {
    const auto r = parseRequest(payload);
    if (const auto* e = std::get_if<ProtocolError>(&r))
        ADD_FAILURE() << payload << " -> " << e->code << ": " << e->message;
    return std::holds_alternative<Request>(r) ? std::get<Request>(r) : Request{};
}

ProtocolError parseFail(const std::string& payload) {
    const auto r = parseRequest(payload);
    if (const auto* e = std::get_if<ProtocolError>(&r))
        return *e;
    ADD_FAILURE() << payload << " was accepted";
    return {};
}

// --- Envelope.

TEST(MessagesTest, InvalidJsonIsBadJson) {
    const auto e = parseFail(R"({"type": "status", "id": )");
    EXPECT_EQ(e.code, errc::kBadJson);
    EXPECT_EQ(e.message.rfind("request: 1:", 0), 0u) << e.message;
    EXPECT_FALSE(e.id);
}

// Found by tests/fuzz (messages): nlohmann throws out_of_range, not parse_error, for a number
// beyond double's range; it escaped the parser and would have ended the daemon.
TEST(MessagesTest, ANumberOutOfRangeIsBadJson) {
    const auto e = parseFail(R"({"type":"status","id":1e999})");
    EXPECT_EQ(e.code, errc::kBadJson);
    EXPECT_EQ(e.message, "request: 1:27: number overflow parsing '1e999'");
    EXPECT_EQ(parseFail("{\"type\":\"teleop\",\"id\":1,\n\"v\":-2E400}").message,
              "request: 2:10: number overflow parsing '-2E400'");
}

TEST(MessagesTest, NonObjectJsonIsBadJson) {
    for (const std::string payload : {"[1, 2]", "42", "\"status\"", "null"}) {
        const auto e = parseFail(payload);
        EXPECT_EQ(e.code, errc::kBadJson) << payload;
        EXPECT_EQ(e.message.rfind("request: expected a JSON object at the top level, got ", 0), 0u)
            << e.message;
    }
}

TEST(MessagesTest, EnvelopeErrors) {
    struct Case {
        std::string payload, code, message;
        std::optional<std::int64_t> id;
    };
    const std::vector<Case> cases = {
        {R"({"type":"status"})", "bad-request", "request: /id: missing required field", {}},
        {R"({"type":"status","id":"7"})",
         "bad-request",
         "request: /id: expected an integer, got string",
         {}},
        {R"({"type":"status","id":1.5})",
         "bad-request",
         "request: /id: expected an integer, got 1.5",
         {}},
        {R"({"type":"status","id":null})",
         "bad-request",
         "request: /id: expected an integer, got null",
         {}},
        {R"({"id":3})", "bad-request", "request: /type: missing required field", 3},
        {R"({"id":3,"type":5})", "bad-request", "request: /type: expected a string, got number", 3},
        {R"({"id":3,"type":""})", "bad-request", "request: /type: must not be empty", 3},
        {R"({"id":4,"type":"fly"})", "unknown-type", "request: /type: unknown request type \"fly\"",
         4},
        {R"({"id":4,"type":"reply"})", "unknown-type",
         "request: /type: unknown request type \"reply\"", 4},
        {R"({"id":4,"type":"event.log"})", "unknown-type",
         "request: /type: unknown request type \"event.log\"", 4},
    };
    for (const auto& c : cases) {
        const auto e = parseFail(c.payload);
        EXPECT_EQ(e.code, c.code) << c.payload;
        EXPECT_EQ(e.message, c.message) << c.payload;
        EXPECT_EQ(e.id, c.id) << c.payload;
    }
}

TEST(MessagesTest, LargeAndNegativeIdsAreIntegers) {
    EXPECT_EQ(parseOk(R"({"type":"status","id":-5})").id, -5);
    EXPECT_EQ(parseOk(R"({"type":"status","id":9007199254740993})").id, 9007199254740993LL);
}

// --- Every request's fields.

TEST(MessagesTest, FieldValidationMessages) {
    struct Case {
        std::string payload, message;
    };
    const std::vector<Case> cases = {
        // hello
        {R"({"type":"hello","id":1,"client":"c","role":"observer"})",
         "hello: /protocol: missing required field"},
        {R"({"type":"hello","id":1,"protocol":"1","client":"c","role":"observer"})",
         "hello: /protocol: expected an integer, got string"},
        {R"({"type":"hello","id":1,"protocol":0,"client":"c","role":"observer"})",
         "hello: /protocol: must be >= 1, got 0"},
        {R"({"type":"hello","id":1,"protocol":1,"role":"observer"})",
         "hello: /client: missing required field"},
        {R"({"type":"hello","id":1,"protocol":1,"client":"","role":"observer"})",
         "hello: /client: must not be empty"},
        {R"({"type":"hello","id":1,"protocol":1,"client":"c"})",
         "hello: /role: missing required field"},
        {R"({"type":"hello","id":1,"protocol":1,"client":"c","role":"admin"})",
         "hello: /role: expected \"controller\" or \"observer\", got \"admin\""},
        {R"({"type":"hello","id":1,"protocol":1,"client":"c","role":"observer","token":7})",
         "hello: /token: expected a string, got number"},
        {R"({"type":"hello","id":1,"protocol":1,"client":"c","role":"observer","tok":"x"})",
         "hello: /tok: unknown field (allowed: type, id, protocol, client, role, token)"},
        // status, map.get and the other requests without fields
        {R"({"type":"status","id":1,"verbose":true})",
         "status: /verbose: unknown field (allowed: type, id)"},
        {R"({"type":"map.get","id":1,"x":1})", "map.get: /x: unknown field (allowed: type, id)"},
        {R"({"type":"learn.stop","id":1,"x":1})",
         "learn.stop: /x: unknown field (allowed: type, id)"},
        {R"({"type":"mission.pause","id":1,"x":1})",
         "mission.pause: /x: unknown field (allowed: type, id)"},
        {R"({"type":"mission.resume","id":1,"x":1})",
         "mission.resume: /x: unknown field (allowed: type, id)"},
        {R"({"type":"mission.abort","id":1,"x":1})",
         "mission.abort: /x: unknown field (allowed: type, id)"},
        {R"({"type":"estop","id":1,"x":1})", "estop: /x: unknown field (allowed: type, id)"},
        // learn.start
        {R"({"type":"learn.start","id":1})", "learn.start: /modality: missing required field"},
        {R"({"type":"learn.start","id":1,"modality":3})",
         "learn.start: /modality: expected a string, got number"},
        {R"({"type":"learn.start","id":1,"modality":"sonar"})",
         "learn.start: /modality: expected one of lights, markers, topo, got \"sonar\""},
        {R"({"type":"learn.start","id":1,"modality":"markers","mode":"roam"})",
         "learn.start: /mode: expected \"supervised\" or \"auto\", got \"roam\""},
        // learn.mark
        {R"({"type":"learn.mark","id":1,"observation_point":""})",
         "learn.mark: /observation_point: must not be empty"},
        {R"({"type":"learn.mark","id":1,"crossing":""})",
         "learn.mark: /crossing: must not be empty"},
        {R"({"type":"learn.mark","id":1,"crossing":["C"]})",
         "learn.mark: /crossing: expected a string, got array"},
        {R"({"type":"learn.mark","id":1,"observation_point":false})",
         "learn.mark: /observation_point: expected a string, got boolean"},
        {R"({"type":"learn.mark","id":1,"label":"C"})",
         "learn.mark: /label: unknown field (allowed: type, id, crossing, observation_point)"},
        // teleop
        {R"({"type":"teleop","id":1,"v":"0.2","w":0})",
         "teleop: /v: expected a number, got string"},
        {R"({"type":"teleop","id":1,"v":0.2})", "teleop: /w: missing required field"},
        {R"({"type":"teleop","id":1,"v":0.2,"w":null})", "teleop: /w: expected a number, got null"},
        {R"({"type":"teleop","id":1,"v":0.2,"w":0,"vv":1})",
         "teleop: /vv: unknown field (allowed: type, id, v, w)"},
        // learn.tour
        {R"({"type":"learn.tour","id":1})", "learn.tour: /via: missing required field"},
        {R"({"type":"learn.tour","id":1,"via":"A,B"})",
         "learn.tour: /via: expected an array, got string"},
        {R"({"type":"learn.tour","id":1,"via":[]})", "learn.tour: /via: must not be empty"},
        {R"({"type":"learn.tour","id":1,"via":["A",2]})",
         "learn.tour: /via/1: expected a string, got number"},
        {R"({"type":"learn.tour","id":1,"via":["A",""]})", "learn.tour: /via/1: must not be empty"},
        // mission.upload
        {R"({"type":"mission.upload","id":1,"sha256":"00"})",
         "mission.upload: /mission_json: missing required field"},
        {R"({"type":"mission.upload","id":1,"mission_json":{},"sha256":"00"})",
         "mission.upload: /mission_json: expected a string, got object"},
        {R"({"type":"mission.upload","id":1,"mission_json":"","sha256":"00"})",
         "mission.upload: /mission_json: must not be empty"},
        {R"({"type":"mission.upload","id":1,"mission_json":"{}"})",
         "mission.upload: /sha256: missing required field"},
        {R"({"type":"mission.upload","id":1,"mission_json":"{}","sha256":"abc"})",
         "mission.upload: /sha256: expected 64 hex digits, got \"abc\""},
        {R"({"type":"mission.upload","id":1,"mission_json":"{}","sha256":")" +
             std::string(63, 'a') + "g\"}",
         "mission.upload: /sha256: expected 64 hex digits, got \"" + std::string(63, 'a') + "g\""},
        // mission.start
        {R"({"type":"mission.start","id":1})",
         "mission.start: /mission_id: missing required field"},
        {R"({"type":"mission.start","id":1,"mission_id":12})",
         "mission.start: /mission_id: expected a string, got number"},
        {R"({"type":"mission.start","id":1,"mission_id":""})",
         "mission.start: /mission_id: must not be empty"},
        // telemetry.subscribe
        {R"({"type":"telemetry.subscribe","id":1})",
         "telemetry.subscribe: /rate_hz: missing required field"},
        {R"({"type":"telemetry.subscribe","id":1,"rate_hz":"10"})",
         "telemetry.subscribe: /rate_hz: expected a number, got string"},
        {R"({"type":"telemetry.subscribe","id":1,"rate_hz":-1})",
         "telemetry.subscribe: /rate_hz: must be between 0 and 50, got -1"},
        {R"({"type":"telemetry.subscribe","id":1,"rate_hz":80.5})",
         "telemetry.subscribe: /rate_hz: must be between 0 and 50, got 80.5"},
    };
    for (const auto& c : cases) {
        const auto e = parseFail(c.payload);
        EXPECT_EQ(e.code, errc::kBadRequest) << c.payload;
        EXPECT_EQ(e.message, c.message) << c.payload;
        EXPECT_EQ(e.id, 1) << c.payload;
    }
}

TEST(MessagesTest, ParsesEveryRequest) {
    const std::string digest(64, 'a');
    struct Case {
        std::string payload;
        RequestBody body;
    };
    const std::vector<Case> cases = {
        {R"({"type":"hello","id":1,"protocol":1,"client":"studio","role":"controller","token":"s3"})",
         Hello{1, "studio", Role::Controller, "s3"}},
        {R"({"type":"hello","id":1,"protocol":1,"client":"viewer","role":"observer"})",
         Hello{1, "viewer", Role::Observer, std::nullopt}},
        {R"({"type":"hello","id":1,"protocol":2,"client":"x","role":"observer","token":null})",
         Hello{2, "x", Role::Observer, std::nullopt}},
        {R"({"type":"status","id":1})", StatusRequest{}},
        {R"({"type":"map.get","id":1})", MapGet{}},
        {R"({"type":"learn.start","id":1,"modality":"lights"})", LearnStart{"lights"}},
        {R"({"type":"learn.start","id":1,"modality":"markers"})", LearnStart{"markers"}},
        {R"({"type":"learn.start","id":1,"modality":"markers","mode":"auto"})",
         LearnStart{"markers", "auto"}},
        {R"({"type":"learn.mark","id":1,"crossing":"C"})", LearnMark{"C", std::nullopt}},
        {R"({"type":"learn.mark","id":1,"observation_point":"P1"})", LearnMark{std::nullopt, "P1"}},
        // Markers learning names the point itself ("P<n>").
        {R"({"type":"learn.mark","id":1})", LearnMark{std::nullopt, std::nullopt}},
        {R"({"type":"learn.mark","id":1,"crossing":null})", LearnMark{std::nullopt, std::nullopt}},
        {R"({"type":"teleop","id":1,"v":0.25,"w":-0.5})", Teleop{0.25, -0.5}},
        {R"({"type":"teleop","id":1,"v":0,"w":1})", Teleop{0.0, 1.0}},
        {R"({"type":"learn.tour","id":1,"via":["A","B","C","A"]})",
         LearnTour{{"A", "B", "C", "A"}}},
        {R"({"type":"learn.stop","id":1})", LearnStop{}},
        {R"({"type":"mission.upload","id":1,"mission_json":"{}","sha256":")" + digest + "\"}",
         MissionUpload{"{}", digest}},
        {R"({"type":"mission.start","id":1,"mission_id":"m1"})", MissionStart{"m1"}},
        {R"({"type":"mission.get","id":1,"mission_id":"m2"})", MissionGet{"m2"}},
        {R"({"type":"mission.pause","id":1})", MissionPause{}},
        {R"({"type":"mission.resume","id":1})", MissionResume{}},
        {R"({"type":"mission.abort","id":1})", MissionAbort{}},
        {R"({"type":"estop","id":1})", Estop{}},
        {R"({"type":"telemetry.subscribe","id":1,"rate_hz":0})", TelemetrySubscribe{0.0}},
        {R"({"type":"telemetry.subscribe","id":1,"rate_hz":50})", TelemetrySubscribe{50.0}},
        {R"({"type":"pose.set","id":1,"x":1.5,"y":-2,"theta":0.25})", PoseSet{1.5, -2.0, 0.25}},
        {R"({"type":"sim.place","id":1,"x":10,"y":0,"theta":3.14})", SimPlace{10.0, 0.0, 3.14}},
    };
    std::set<std::size_t> seen;
    for (const auto& c : cases) {
        const Request r = parseOk(c.payload);
        EXPECT_EQ(r.id, 1);
        EXPECT_EQ(r.body, c.body) << c.payload;
        seen.insert(c.body.index());
    }
    EXPECT_EQ(seen.size(), std::variant_size_v<RequestBody>) << "a request type lacks a case";
}

TEST(MessagesTest, RequestsRoundTrip) {
    const std::vector<RequestBody> bodies = {
        Hello{1, "studio", Role::Controller, "tok"},
        Hello{1, "obs", Role::Observer, std::nullopt},
        StatusRequest{},
        MapGet{},
        LearnStart{"topo"},
        LearnMark{"C", "P2"},
        Teleop{0.123456789012345, -1e-9},
        LearnTour{{"A", "B"}},
        LearnStop{},
        MissionUpload{"{\"format\":\"waymark-mission\"}\n", std::string(64, 'F')},
        MissionStart{"m-7"},
        MissionGet{"m-8"},
        MissionPause{},
        MissionResume{},
        MissionAbort{},
        Estop{},
        TelemetrySubscribe{12.5},
        PoseSet{1.0, 2.0, -0.5},
        SimPlace{3.0, 4.0, 1.0},
    };
    std::int64_t id = 100;
    for (const auto& body : bodies) {
        const Request sent{id++, body};
        const std::string text = serializeRequest(sent);
        EXPECT_EQ(parseOk(text), sent) << text;
        EXPECT_EQ(Json::parse(text)["type"], std::string(sent.type()));
    }
}

TEST(MessagesTest, RequestTypesAndCommands) {
    EXPECT_EQ(requestType(LearnTour{}), "learn.tour");
    EXPECT_EQ(requestType(TelemetrySubscribe{}), "telemetry.subscribe");
    // Observers may read: hello, status, map.get, mission.get, telemetry.subscribe.
    for (const RequestBody& b : std::vector<RequestBody>{Hello{}, StatusRequest{}, MapGet{},
                                                         MissionGet{}, TelemetrySubscribe{}})
        EXPECT_FALSE(isCommand(b)) << requestType(b);
    for (const RequestBody& b :
         std::vector<RequestBody>{LearnStart{}, LearnMark{}, Teleop{}, LearnTour{}, LearnStop{},
                                  MissionUpload{}, MissionStart{}, MissionPause{}, MissionResume{},
                                  MissionAbort{}, Estop{}, PoseSet{}, SimPlace{}})
        EXPECT_TRUE(isCommand(b)) << requestType(b);
}

TEST(MessagesTest, MissionGetReplyRoundTripsAndNamesBadFields) {
    const MissionGetReply r{"m3", R"({"format":"waymark-mission"})", std::string(64, 'a')};
    EXPECT_EQ(parseMissionGetReply(toFields(r)), r);
    Json bad = toFields(r);
    bad["sha256"] = "abc";
    try {
        parseMissionGetReply(bad);
        ADD_FAILURE() << "a short digest was accepted";
    } catch (const waymark::InputError& e) {
        EXPECT_STREQ(e.what(), "mission.get reply: /sha256: expected 64 hex digits, got \"abc\"");
    }
}

// --- Checksum.

TEST(MessagesTest, MissionChecksum) {
    const std::string mission = "{\"format\": \"waymark-mission\", \"name\": \"é\"}";
    const std::string digest = sha256Hex(mission);
    EXPECT_FALSE(verifyMissionUpload(mission, digest));
    std::string upper = digest;
    for (char& ch : upper)
        ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    EXPECT_FALSE(verifyMissionUpload(MissionUpload{mission, upper}));

    std::string wrong = digest;
    wrong[0] = wrong[0] == '0' ? '1' : '0';
    const auto e = verifyMissionUpload(mission, wrong);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->code, errc::kChecksum);
    EXPECT_EQ(e->message, "mission.upload: /sha256: does not match mission_json (its SHA-256 is " +
                              digest + ")");
    // One changed byte of the mission fails too.
    EXPECT_TRUE(verifyMissionUpload(mission + " ", digest));
}

TEST(MessagesTest, KnownDigest) {
    EXPECT_FALSE(verifyMissionUpload(
        "abc", "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
}

// --- Replies and events.

// The token check (waymarkd's hello) compares digests in constant time: equal only when equal.
TEST(MessagesTest, SecretsEqualOnlyWhenEqual) {
    EXPECT_TRUE(secretsEqual("s3cret", "s3cret"));
    EXPECT_TRUE(secretsEqual("", ""));
    EXPECT_FALSE(secretsEqual("s3cret", "s3cre"));
    EXPECT_FALSE(secretsEqual("s3cret", "s3cret\n"));
    EXPECT_FALSE(secretsEqual("s3cret", "S3cret"));
    EXPECT_FALSE(secretsEqual("", "x"));
}

TEST(MessagesTest, MakeReplyAndError) {
    EXPECT_EQ(makeReply(3), R"({"type":"reply","re":3,"ok":true})");
    EXPECT_EQ(makeReply(4, Json{{"mission_id", "m1"}}),
              R"({"type":"reply","re":4,"ok":true,"mission_id":"m1"})");
    EXPECT_EQ(
        makeError(5, errc::kBusy, "another controller is connected"),
        R"({"type":"reply","re":5,"ok":false,"error":{"code":"busy","message":"another controller is connected"}})");
    EXPECT_EQ(
        makeError(ProtocolError{"bad-json", "request: 1:2: oops", std::nullopt}),
        R"({"type":"reply","re":null,"ok":false,"error":{"code":"bad-json","message":"request: 1:2: oops"}})");
    EXPECT_THROW(makeReply(1, Json{{"ok", false}}), std::invalid_argument);
    EXPECT_THROW(makeReply(1, Json::array()), std::invalid_argument);
    EXPECT_THROW(makeEvent("telemetry", Json::object()), std::invalid_argument);
    EXPECT_EQ(makeEvent("event.log", Json{{"level", "info"}, {"message", "hi"}}),
              R"({"type":"event.log","level":"info","message":"hi"})");
}

TEST(MessagesTest, RepliesParseOnTheClient) {
    const auto ok = parseServerMessage(makeReply(9, toFields(MissionUploadReply{"m9"})));
    ASSERT_TRUE(std::holds_alternative<Reply>(ok));
    const Reply& r = std::get<Reply>(ok);
    EXPECT_EQ(r.re, 9);
    EXPECT_TRUE(r.ok);
    EXPECT_FALSE(r.error);
    EXPECT_EQ(parseMissionUploadReply(r.fields).mission_id, "m9");

    const auto bad = parseServerMessage(makeError(std::nullopt, errc::kBadJson, "nope"));
    ASSERT_TRUE(std::holds_alternative<Reply>(bad));
    const Reply& e = std::get<Reply>(bad);
    EXPECT_FALSE(e.re);
    EXPECT_FALSE(e.ok);
    ASSERT_TRUE(e.error);
    EXPECT_EQ(*e.error, (ErrorInfo{"bad-json", "nope"}));
}

TEST(MessagesTest, TypedRepliesRoundTrip) {
    const HelloReply hello{1, "waymarkd 0.1", Role::Controller, true};
    EXPECT_EQ(parseHelloReply(toFields(hello)), hello);
    const StatusReply idle{RobotState::Idle, Pose{0, 0, 0}, std::nullopt, std::nullopt};
    EXPECT_EQ(parseStatusReply(toFields(idle)), idle);
    EXPECT_TRUE(toFields(idle)["map_id"].is_null());
    const StatusReply nav{RobotState::Navigating, Pose{1.5, -2.25, 3.0}, "abc",
                          MissionProgress{"m1", 2, 0.4}};
    EXPECT_EQ(parseStatusReply(toFields(nav)), nav);
    EXPECT_EQ(parseLearnStopReply(toFields(LearnStopReply{"abc"})).map_id, "abc");
    const MapGetReply map{Json{{"format", "waymark-robot-map"}, {"version", 1}}, nullptr};
    EXPECT_EQ(parseMapGetReply(toFields(map)), map);
    EXPECT_FALSE(toFields(map).contains("marker_map"));
    const MapGetReply markers{nullptr, Json{{"format", "waymark-marker-map"}, {"version", 1}}};
    EXPECT_EQ(parseMapGetReply(toFields(markers)), markers);
    EXPECT_FALSE(toFields(markers).contains("map"));
    const MapGetReply topo{nullptr, nullptr, Json{{"format", "waymark-topo-map"}, {"version", 1}}};
    EXPECT_EQ(parseMapGetReply(toFields(topo)), topo);
    EXPECT_FALSE(toFields(topo).contains("map"));
    try {
        parseMapGetReply(Json{{"map", Json::object()}, {"marker_map", Json::object()}});
        ADD_FAILURE() << "accepted";
    } catch (const InputError& err) {
        EXPECT_STREQ(err.what(),
                     "map.get reply: expected one of \"map\", \"marker_map\", \"topo_map\"");
    }
    try {
        parseMapGetReply(Json{{"marker_map", 3}});
        ADD_FAILURE() << "accepted";
    } catch (const InputError& err) {
        EXPECT_STREQ(err.what(), "map.get reply: /marker_map: expected an object, got number");
    }
    const LearnMarkReply mark{"O1", {"A01", "A02"}, {{"A03", "corner spread 2.1 px"}}, true, 31, 1};
    EXPECT_EQ(parseLearnMarkReply(toFields(mark)), mark);
    try {
        parseLearnMarkReply(Json{{"observation_point", "O1"}, {"codes", {1}}});
        ADD_FAILURE() << "accepted";
    } catch (const InputError& err) {
        EXPECT_STREQ(err.what(), "learn.mark reply: /codes/0: expected a string, got number");
    }

    try {
        parseStatusReply(Json{{"state", "flying"}, {"pose", Json::object()}});
        ADD_FAILURE() << "accepted";
    } catch (const InputError& err) {
        EXPECT_STREQ(err.what(), "status reply: /state: expected one of idle, learning, "
                                 "navigating, paused, stopped, got \"flying\"");
    }
    try {
        parseStatusReply(Json{{"state", "idle"}, {"pose", Json{{"x", 0}, {"y", "0"}}}});
        ADD_FAILURE() << "accepted";
    } catch (const InputError& err) {
        EXPECT_STREQ(err.what(), "status reply: /pose/y: expected a number, got string");
    }
}

TEST(MessagesTest, EventsRoundTrip) {
    TelemetryEvent full;
    full.t = 12.5;
    full.state = RobotState::Navigating;
    full.pose = Pose{1, 2, 0.5};
    full.velocity = Velocity{0.4, -0.1};
    full.mission = MissionProgress{"m1", 3, 0.75};
    full.truth_pose = Pose{1.1, 2.05, 0.49};
    full.corrections = 4;
    full.pose_error_m = 0.12;
    TelemetryEvent bare;
    bare.t = 0.1;
    TelemetryEvent located = bare, believing = bare; // a topological mission
    located.topo = TopoTelemetry{TopoWireState{3, 0}, {}};
    believing.topo = TopoTelemetry{std::nullopt, {{TopoWireState{1, 1}, 0.75}, {{4, 0}, 0.25}}};
    const std::vector<Event> events = {
        full,
        bare,
        located,
        believing,
        MissionEvent{"m1", MissionState::Done, ""},
        MissionEvent{"m1", MissionState::Failed, "lost: no light for 30 m"},
        LearnEvent{"tour-done", Json::object()},
        LearnEvent{"stopped", Json{{"map_id", "abc"}, {"lights", 12}}},
        LogEvent{LogLevel::Warning, "light not found"},
    };
    for (const auto& ev : events) {
        const std::string text = serializeEvent(ev);
        const auto parsed = parseServerMessage(text);
        ASSERT_TRUE(std::holds_alternative<Event>(parsed)) << text;
        EXPECT_EQ(std::get<Event>(parsed), ev) << text;
        EXPECT_EQ(Json::parse(text)["type"], std::string(eventType(ev)));
    }
    // Telemetry without a mission says so with null; simulation-only fields are left out.
    const Json bareJson = Json::parse(serializeEvent(bare));
    EXPECT_TRUE(bareJson["mission"].is_null());
    EXPECT_FALSE(bareJson.contains("truth_pose"));
    EXPECT_FALSE(bareJson.contains("corrections"));
    EXPECT_FALSE(bareJson.contains("pose_error_m"));
    EXPECT_EQ(serializeEvent(MissionEvent{"m1", MissionState::Aborted, "operator"}),
              R"({"type":"event.mission","id":"m1","state":"aborted","reason":"operator"})");
}

TEST(MessagesTest, ServerMessageErrors) {
    const auto unknown = parseServerMessage(R"({"type":"event.future","x":1})");
    ASSERT_TRUE(std::holds_alternative<ProtocolError>(unknown));
    EXPECT_EQ(std::get<ProtocolError>(unknown).code, errc::kUnknownType);

    const auto badField = parseServerMessage(R"({"type":"event.mission","id":"m","state":"won"})");
    ASSERT_TRUE(std::holds_alternative<ProtocolError>(badField));
    EXPECT_EQ(std::get<ProtocolError>(badField).message,
              "event.mission: /state: expected one of running, done, aborted, failed, got \"won\"");

    const auto negativeError = parseServerMessage(
        R"({"type":"event.telemetry","t":1,"state":"idle","pose":{"x":0,"y":0,"theta":0},)"
        R"("velocity":{"v":0,"w":0},"mission":null,"pose_error_m":-0.5})");
    ASSERT_TRUE(std::holds_alternative<ProtocolError>(negativeError));
    EXPECT_EQ(std::get<ProtocolError>(negativeError).message,
              "event.telemetry: /pose_error_m: must be >= 0, got -0.5");

    const auto notJson = parseServerMessage("{");
    ASSERT_TRUE(std::holds_alternative<ProtocolError>(notJson));
    EXPECT_EQ(std::get<ProtocolError>(notJson).code, errc::kBadJson);

    // Unknown fields are ignored on the client side (servers may add fields).
    const auto extra =
        parseServerMessage(R"({"type":"event.log","level":"info","message":"m","source":"nav"})");
    ASSERT_TRUE(std::holds_alternative<Event>(extra));
}

// --- Codes and documentation.

TEST(MessagesTest, ErrorCodesAreDistinctAndDocumented) {
    const std::set<std::string_view> codes(errc::kAll.begin(), errc::kAll.end());
    EXPECT_EQ(codes.size(), errc::kAll.size());
    std::ifstream in(std::string(WAYMARK_SOURCE_DIR) + "/docs/protocol.md");
    ASSERT_TRUE(in) << "docs/protocol.md missing";
    std::stringstream doc;
    doc << in.rdbuf();
    for (const auto code : errc::kAll)
        EXPECT_NE(doc.str().find("`" + std::string(code) + "`"), std::string::npos) << code;
    const std::vector<RequestBody> all = {
        Hello{},        StatusRequest{}, MapGet{},       LearnStart{},    LearnMark{},
        Teleop{},       LearnTour{},     LearnStop{},    MissionUpload{}, MissionStart{},
        MissionPause{}, MissionResume{}, MissionAbort{}, Estop{},         TelemetrySubscribe{},
        PoseSet{},      SimPlace{}};
    for (const auto& b : all)
        EXPECT_NE(doc.str().find("`" + std::string(requestType(b)) + "`"), std::string::npos)
            << requestType(b);
}

} // namespace
} // namespace waymark::protocol
