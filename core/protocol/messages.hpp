#pragma once

#include "protocol/error_codes.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

// The messages of the robot protocol (DESIGN.md §4; docs/protocol.md is the full reference):
// plain structs, their validation and their JSON text. Shared by the daemon and the studio.
namespace waymark::protocol {

inline constexpr std::int64_t kProtocolVersion = 1;
// telemetry.subscribe accepts 0 (unsubscribe) up to this rate.
inline constexpr double kMaxTelemetryRateHz = 50.0;
// Learning modalities accepted by learn.start.
inline constexpr std::array<std::string_view, 3> kModalities = {"lights", "markers", "topo"};

enum class Role { Controller, Observer };
enum class RobotState { Idle, Learning, Navigating, Paused, Stopped };
enum class MissionState { Running, Done, Aborted, Failed };
enum class LogLevel { Debug, Info, Warning, Error };

// Wire names ("controller", "navigating", "aborted", "warning", ...).
std::string_view toString(Role role);
std::string_view toString(RobotState state);
std::string_view toString(MissionState state);
std::string_view toString(LogLevel level);
// Parse a wire name; nothing when unknown.
std::optional<Role> roleFromString(std::string_view s);
std::optional<RobotState> robotStateFromString(std::string_view s);
std::optional<MissionState> missionStateFromString(std::string_view s);
std::optional<LogLevel> logLevelFromString(std::string_view s);

// ---------------------------------------------------------------------------------------------
// Requests. Each body names its wire type and whether it is a command (refused with
// `forbidden` for observers). The fields sit beside "type" and "id" in one flat object.

struct Hello {
    static constexpr std::string_view kType = "hello";
    static constexpr bool kCommand = false;
    std::int64_t protocol = kProtocolVersion;
    std::string client;
    Role role = Role::Observer;
    std::optional<std::string> token;
    bool operator==(const Hello&) const = default;
};
struct StatusRequest {
    static constexpr std::string_view kType = "status";
    static constexpr bool kCommand = false;
    bool operator==(const StatusRequest&) const = default;
};
struct MapGet {
    static constexpr std::string_view kType = "map.get";
    static constexpr bool kCommand = false;
    bool operator==(const MapGet&) const = default;
};
struct LearnStart {
    static constexpr std::string_view kType = "learn.start";
    static constexpr bool kCommand = true;
    std::string modality;            // one of kModalities
    std::optional<std::string> mode; // "supervised" or "auto"; absent: the modality's default
    bool operator==(const LearnStart&) const = default;
};
// Both optional, each read by its modality: `crossing` labels the landmark under the robot
// (lights, topo; required there); `observation_point` names the place the robot stands
// (markers; absent: named automatically, "P<n>").
struct LearnMark {
    static constexpr std::string_view kType = "learn.mark";
    static constexpr bool kCommand = true;
    std::optional<std::string> crossing;
    std::optional<std::string> observation_point;
    bool operator==(const LearnMark&) const = default;
};
struct Teleop {
    static constexpr std::string_view kType = "teleop";
    static constexpr bool kCommand = true;
    double v = 0.0; // m/s, forward positive
    double w = 0.0; // rad/s, counter-clockwise positive
    bool operator==(const Teleop&) const = default;
};
// Simulation only: the autopilot drives the walk over these corridor nodes.
struct LearnTour {
    static constexpr std::string_view kType = "learn.tour";
    static constexpr bool kCommand = true;
    std::vector<std::string> via;
    bool operator==(const LearnTour&) const = default;
};
struct LearnStop {
    static constexpr std::string_view kType = "learn.stop";
    static constexpr bool kCommand = true;
    bool operator==(const LearnStop&) const = default;
};
struct MissionUpload {
    static constexpr std::string_view kType = "mission.upload";
    static constexpr bool kCommand = true;
    std::string mission_json; // the waymark-mission file's text
    std::string sha256;       // 64 hex digits of SHA-256 over mission_json's UTF-8 bytes
    bool operator==(const MissionUpload&) const = default;
};
// Asks for a stored mission back (read-back): the robot's own serialisation of what it stored.
struct MissionGet {
    static constexpr std::string_view kType = "mission.get";
    static constexpr bool kCommand = false;
    std::string mission_id;
    bool operator==(const MissionGet&) const = default;
};
struct MissionStart {
    static constexpr std::string_view kType = "mission.start";
    static constexpr bool kCommand = true;
    std::string mission_id;
    bool operator==(const MissionStart&) const = default;
};
struct MissionPause {
    static constexpr std::string_view kType = "mission.pause";
    static constexpr bool kCommand = true;
    bool operator==(const MissionPause&) const = default;
};
struct MissionResume {
    static constexpr std::string_view kType = "mission.resume";
    static constexpr bool kCommand = true;
    bool operator==(const MissionResume&) const = default;
};
struct MissionAbort {
    static constexpr std::string_view kType = "mission.abort";
    static constexpr bool kCommand = true;
    bool operator==(const MissionAbort&) const = default;
};
struct Estop {
    static constexpr std::string_view kType = "estop";
    static constexpr bool kCommand = true;
    bool operator==(const Estop&) const = default;
};
struct TelemetrySubscribe {
    static constexpr std::string_view kType = "telemetry.subscribe";
    static constexpr bool kCommand = false;
    double rate_hz = 10.0; // 0 unsubscribes; at most kMaxTelemetryRateHz
    bool operator==(const TelemetrySubscribe&) const = default;
};

// Sets the robot's pose estimate (robot-map frame): the operator telling the robot where it is.
struct PoseSet {
    static constexpr std::string_view kType = "pose.set";
    static constexpr bool kCommand = true;
    double x = 0.0, y = 0.0, theta = 0.0;
    bool operator==(const PoseSet&) const = default;
};
// Simulation only: carries the simulated robot to a true pose in the world (odometry unchanged).
struct SimPlace {
    static constexpr std::string_view kType = "sim.place";
    static constexpr bool kCommand = true;
    double x = 0.0, y = 0.0, theta = 0.0;
    bool operator==(const SimPlace&) const = default;
};

using RequestBody =
    std::variant<Hello, StatusRequest, MapGet, LearnStart, LearnMark, Teleop, LearnTour, LearnStop,
                 MissionUpload, MissionGet, MissionStart, MissionPause, MissionResume, MissionAbort,
                 Estop, TelemetrySubscribe, PoseSet, SimPlace>;

// Returns the wire type of `body` ("hello", "learn.start", ...).
std::string_view requestType(const RequestBody& body);
// Returns whether `body` is a command, which observers may not send.
bool isCommand(const RequestBody& body);

struct Request {
    std::int64_t id = 0;
    RequestBody body;
    std::string_view type() const { return requestType(body); }
    bool operator==(const Request&) const = default;
};

// A message that cannot be served. `id` is the request's id when it could be read, so that
// the error reply can carry it in "re".
struct ProtocolError {
    std::string code;
    std::string message;
    std::optional<std::int64_t> id;
    bool operator==(const ProtocolError&) const = default;
};

using RequestParse = std::variant<Request, ProtocolError>;

// Parses and validates one frame payload from a client. Errors: bad-json (not JSON, or not an
// object), bad-request (bad "id" or "type", or a bad field; the message names it as
// "<type>: <pointer>: <problem>"), unknown-type.
RequestParse parseRequest(const std::string& payload);

// Returns the JSON text of a request (what a client sends).
std::string serializeRequest(const Request& request);
std::string serializeRequest(std::int64_t id, const RequestBody& body);

// Returns nothing when `digestHex` (any case) is the SHA-256 of `missionJson`'s bytes, else a
// `checksum` error.
std::optional<ProtocolError> verifyMissionUpload(const std::string& missionJson,
                                                 const std::string& digestHex);
std::optional<ProtocolError> verifyMissionUpload(const MissionUpload& upload);

// ---------------------------------------------------------------------------------------------
// Replies.

// Returns {"type":"reply","re":id,"ok":true, ...fields}. `fields` must be an object without
// the keys type, re, ok, error (std::invalid_argument otherwise).
std::string makeReply(std::int64_t id,
                      const nlohmann::ordered_json& fields = nlohmann::ordered_json::object());
// Returns {"type":"reply","re":id|null,"ok":false,"error":{"code","message"}}.
std::string makeError(std::optional<std::int64_t> id, std::string_view code,
                      const std::string& message);
std::string makeError(const ProtocolError& error);

struct Pose {
    double x = 0.0, y = 0.0, theta = 0.0; // m, m, rad (robot-map frame)
    bool operator==(const Pose&) const = default;
};
struct Velocity {
    double v = 0.0, w = 0.0; // m/s, rad/s
    bool operator==(const Velocity&) const = default;
};
struct MissionProgress {
    std::string id;
    std::int64_t step = 0; // 0-based index of the step being driven
    double progress = 0.0; // fraction of the mission's length done, 0..1
    bool operator==(const MissionProgress&) const = default;
};

struct HelloReply {
    std::int64_t protocol = kProtocolVersion;
    std::string server;
    Role role = Role::Observer;
    bool simulation = false;
    bool operator==(const HelloReply&) const = default;
};
struct StatusReply {
    RobotState state = RobotState::Idle;
    Pose pose;
    std::optional<std::string> map_id;      // null: no map yet
    std::optional<MissionProgress> mission; // null: no mission loaded
    bool operator==(const StatusReply&) const = default;
};
struct LearnStopReply {
    std::string map_id;
    bool operator==(const LearnStopReply&) const = default;
};
// Exactly one of the two is set, by the modality of the robot's current map.
struct MapGetReply {
    nlohmann::ordered_json map;        // a waymark-robot-map object (docs/formats.md), or null
    nlohmann::ordered_json marker_map; // a waymark-marker-map object, or null
    nlohmann::ordered_json topo_map;   // a waymark-topo-map object, or null
    bool operator==(const MapGetReply&) const = default;
};
// The reply to a markers learn.mark, sent when the head sweep has ended.
struct LearnMarkReply {
    std::string observation_point;
    std::vector<std::string> codes; // labels mapped at this point
    struct Rejected {
        std::string label, reason;
        bool operator==(const Rejected&) const = default;
    };
    std::vector<Rejected> rejected; // codes seen but refused by the confidence check
    bool added = true;              // false: no code mapped, the point was not added
    std::int64_t images = 0;        // head images taken
    std::int64_t global_maps = 0;   // global maps of the map being learned, after this point
    bool operator==(const LearnMarkReply&) const = default;
};
struct MissionUploadReply {
    std::string mission_id;
    bool operator==(const MissionUploadReply&) const = default;
};
struct MissionGetReply {
    std::string mission_id;
    std::string mission_json; // the stored mission, as the robot serialises it
    std::string sha256;       // of mission_json's UTF-8 bytes
    bool operator==(const MissionGetReply&) const = default;
};

// The reply fields (for makeReply) of each typed reply.
nlohmann::ordered_json toFields(const HelloReply& reply);
nlohmann::ordered_json toFields(const StatusReply& reply);
nlohmann::ordered_json toFields(const LearnStopReply& reply);
nlohmann::ordered_json toFields(const MapGetReply& reply);
nlohmann::ordered_json toFields(const MissionUploadReply& reply);
nlohmann::ordered_json toFields(const MissionGetReply& reply);
nlohmann::ordered_json toFields(const LearnMarkReply& reply);

// Read typed replies from Reply::fields. Unknown fields are ignored. Throw InputError.
HelloReply parseHelloReply(const nlohmann::ordered_json& fields);
StatusReply parseStatusReply(const nlohmann::ordered_json& fields);
LearnStopReply parseLearnStopReply(const nlohmann::ordered_json& fields);
MapGetReply parseMapGetReply(const nlohmann::ordered_json& fields);
MissionUploadReply parseMissionUploadReply(const nlohmann::ordered_json& fields);
MissionGetReply parseMissionGetReply(const nlohmann::ordered_json& fields);
LearnMarkReply parseLearnMarkReply(const nlohmann::ordered_json& fields);

// ---------------------------------------------------------------------------------------------
// Events (pushed by the robot; types start with "event.").

// Topological telemetry: the robot's state on its topological map (a branch index and the end it
// drives toward) when known, else the localisation belief's leading states.
struct TopoWireState {
    std::int64_t branch = -1, toward = 1;
    bool operator==(const TopoWireState&) const = default;
};
struct TopoTelemetry {
    std::optional<TopoWireState> state;
    std::vector<std::pair<TopoWireState, double>> belief; // best first, at most 8
    bool operator==(const TopoTelemetry&) const = default;
};

struct TelemetryEvent {
    static constexpr std::string_view kType = "event.telemetry";
    double t = 0.0; // robot clock, s
    RobotState state = RobotState::Idle;
    Pose pose;
    Velocity velocity;
    std::optional<MissionProgress> mission;  // null when no mission runs
    std::optional<Pose> truth_pose;          // simulation only
    std::optional<double> pose_error_m;      // simulation only: error against the map nearby
    std::optional<std::int64_t> corrections; // landmark pose corrections in this mission
    std::optional<TopoTelemetry> topo;       // topological missions only
    bool operator==(const TelemetryEvent&) const = default;
};
struct MissionEvent {
    static constexpr std::string_view kType = "event.mission";
    std::string id;
    MissionState state = MissionState::Running;
    std::string reason;                   // may be empty (then not sent)
    std::optional<std::int64_t> waypoint; // running: the route waypoint just reached
    bool operator==(const MissionEvent&) const = default;
};
// `state`: e.g. "tour-done" (docs/protocol.md; clients ignore states they do not know);
// `details`: the other members of the event, verbatim.
struct LearnEvent {
    static constexpr std::string_view kType = "event.learn";
    std::string state;
    nlohmann::ordered_json details = nlohmann::ordered_json::object();
    bool operator==(const LearnEvent&) const = default;
};
struct LogEvent {
    static constexpr std::string_view kType = "event.log";
    LogLevel level = LogLevel::Info;
    std::string message;
    bool operator==(const LogEvent&) const = default;
};

using Event = std::variant<TelemetryEvent, MissionEvent, LearnEvent, LogEvent>;

// Returns {"type": type, ...fields}. `type` must start with "event." and `fields` must be an
// object without "type" (std::invalid_argument otherwise).
std::string makeEvent(std::string_view type,
                      const nlohmann::ordered_json& fields = nlohmann::ordered_json::object());
// Returns the wire type of `event`.
std::string_view eventType(const Event& event);
// Returns the JSON text of `event`.
std::string serializeEvent(const Event& event);

// ---------------------------------------------------------------------------------------------
// What a client receives.

struct ErrorInfo {
    std::string code;
    std::string message;
    bool operator==(const ErrorInfo&) const = default;
};
struct Reply {
    std::optional<std::int64_t> re; // null when the request's id could not be read
    bool ok = true;
    nlohmann::ordered_json fields = nlohmann::ordered_json::object(); // all but type/re/ok/error
    std::optional<ErrorInfo> error;                                   // set exactly when !ok
    bool operator==(const Reply&) const = default;
};

using ServerMessageParse = std::variant<Reply, Event, ProtocolError>;

// Parses one frame payload from the robot: a reply or a known event. Unknown fields are
// ignored; an unknown event type gives unknown-type (a client may skip it), other problems
// bad-json or bad-request.
ServerMessageParse parseServerMessage(const std::string& payload);

} // namespace waymark::protocol
