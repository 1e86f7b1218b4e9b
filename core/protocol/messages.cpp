#include "protocol/messages.hpp"

#include "base/input_error.hpp"
#include "base/json_fields.hpp"
#include "base/json_file.hpp"
#include "base/sha256.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <utility>

namespace waymark::protocol {

namespace {

using Json = nlohmann::ordered_json;

// Strict on requests would be pointless on output: never throw for a stray byte in a message.
std::string dumpJson(const Json& j) {
    return j.dump(-1, ' ', false, nlohmann::detail::error_handler_t::replace);
}

template <class Enum, std::size_t N>
std::optional<Enum> lookup(const std::array<std::string_view, N>& names, std::string_view s) {
    for (std::size_t i = 0; i < N; ++i)
        if (names[i] == s)
            return static_cast<Enum>(i);
    return std::nullopt;
}

constexpr std::array<std::string_view, 2> kRoleNames = {"controller", "observer"};
constexpr std::array<std::string_view, 5> kRobotStateNames = {"idle", "learning", "navigating",
                                                              "paused", "stopped"};
constexpr std::array<std::string_view, 4> kMissionStateNames = {"running", "done", "aborted",
                                                                "failed"};
constexpr std::array<std::string_view, 4> kLogLevelNames = {"debug", "info", "warning", "error"};

template <std::size_t N> std::string joinNames(const std::array<std::string_view, N>& names) {
    std::string out;
    for (const auto n : names) {
        if (!out.empty())
            out += ", ";
        out += n;
    }
    return out;
}

// Reads string member `key` as one of `names`; the message lists the allowed values.
template <class Enum, std::size_t N>
Enum requireEnum(const JsonCursor& c, std::string_view key,
                 const std::array<std::string_view, N>& names) {
    const JsonCursor v = c.child(key);
    const auto parsed = lookup<Enum>(names, v.string());
    if (!parsed)
        v.fail("expected one of " + joinNames(names) + ", got " + v.value().dump());
    return *parsed;
}

// Optional fields may be absent or null.
std::optional<JsonCursor> presentChild(const JsonCursor& c, std::string_view key) {
    auto v = c.optionalChild(key);
    if (v && v->value().is_null())
        return std::nullopt;
    return v;
}

std::optional<std::string> optionalNonEmptyString(const JsonCursor& c, std::string_view key) {
    const auto v = presentChild(c, key);
    if (!v)
        return std::nullopt;
    std::string s = v->string();
    if (s.empty())
        v->fail("must not be empty");
    return s;
}

bool isHexDigest(const std::string& s) {
    return s.size() == 64 &&
           std::all_of(s.begin(), s.end(), [](unsigned char ch) { return std::isxdigit(ch) != 0; });
}

// Returns field `key` of `c`, 64 hex digits (a SHA-256); else fails naming it.
std::string requireDigest(const JsonCursor& c, const std::string& key) {
    const JsonCursor s = c.child(key);
    std::string digest = s.string();
    if (!isHexDigest(digest))
        s.fail("expected 64 hex digits, got " + s.value().dump());
    return digest;
}

std::string lowercase(std::string s) {
    for (char& ch : s)
        ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return s;
}

// --- Request bodies: validation. Unknown keys are checked first, so that a misspelt field is
// reported as such rather than as the correct one missing.

void readBody(const JsonCursor& c, Hello& b) {
    c.rejectUnknownKeys({"type", "id", "protocol", "client", "role", "token"});
    const JsonCursor p = c.child("protocol");
    b.protocol = p.integer();
    if (b.protocol < 1)
        p.fail("must be >= 1, got " + p.value().dump());
    b.client = c.requireNonEmptyString("client");
    const JsonCursor r = c.child("role");
    const auto role = roleFromString(r.string());
    if (!role)
        r.fail("expected \"controller\" or \"observer\", got " + r.value().dump());
    b.role = *role;
    if (const auto t = presentChild(c, "token"))
        b.token = t->string();
}

void readBody(const JsonCursor& c, StatusRequest&) {
    c.rejectUnknownKeys({"type", "id"});
}
void readBody(const JsonCursor& c, MapGet&) {
    c.rejectUnknownKeys({"type", "id"});
}

void readBody(const JsonCursor& c, LearnStart& b) {
    c.rejectUnknownKeys({"type", "id", "modality", "mode"});
    const JsonCursor m = c.child("modality");
    b.modality = m.string();
    if (std::find(kModalities.begin(), kModalities.end(), b.modality) == kModalities.end())
        m.fail("expected one of " + joinNames(kModalities) + ", got " + m.value().dump());
    if (c.has("mode")) {
        const JsonCursor mode = c.child("mode");
        b.mode = mode.string();
        if (*b.mode != "supervised" && *b.mode != "auto")
            mode.fail("expected \"supervised\" or \"auto\", got " + mode.value().dump());
    }
}

void readBody(const JsonCursor& c, LearnMark& b) {
    c.rejectUnknownKeys({"type", "id", "crossing", "observation_point"});
    b.crossing = optionalNonEmptyString(c, "crossing");
    b.observation_point = optionalNonEmptyString(c, "observation_point");
}

void readBody(const JsonCursor& c, Teleop& b) {
    c.rejectUnknownKeys({"type", "id", "v", "w"});
    b.v = c.requireNumber("v");
    b.w = c.requireNumber("w");
}

void readBody(const JsonCursor& c, LearnTour& b) {
    c.rejectUnknownKeys({"type", "id", "via"});
    const JsonCursor via = c.requireArray("via");
    if (via.size() == 0)
        via.fail("must not be empty");
    for (const JsonCursor& item : via.items()) {
        std::string node = item.string();
        if (node.empty())
            item.fail("must not be empty");
        b.via.push_back(std::move(node));
    }
}

void readBody(const JsonCursor& c, LearnStop&) {
    c.rejectUnknownKeys({"type", "id"});
}

void readBody(const JsonCursor& c, MissionUpload& b) {
    c.rejectUnknownKeys({"type", "id", "mission_json", "sha256"});
    b.mission_json = c.requireNonEmptyString("mission_json");
    b.sha256 = requireDigest(c, "sha256");
}

void readBody(const JsonCursor& c, MissionGet& b) {
    c.rejectUnknownKeys({"type", "id", "mission_id"});
    b.mission_id = c.requireNonEmptyString("mission_id");
}

void readBody(const JsonCursor& c, MissionStart& b) {
    c.rejectUnknownKeys({"type", "id", "mission_id"});
    b.mission_id = c.requireNonEmptyString("mission_id");
}

void readBody(const JsonCursor& c, MissionPause&) {
    c.rejectUnknownKeys({"type", "id"});
}
void readBody(const JsonCursor& c, MissionResume&) {
    c.rejectUnknownKeys({"type", "id"});
}
void readBody(const JsonCursor& c, MissionAbort&) {
    c.rejectUnknownKeys({"type", "id"});
}
void readBody(const JsonCursor& c, Estop&) {
    c.rejectUnknownKeys({"type", "id"});
}

void readBody(const JsonCursor& c, TelemetrySubscribe& b) {
    c.rejectUnknownKeys({"type", "id", "rate_hz"});
    const JsonCursor r = c.child("rate_hz");
    b.rate_hz = r.number();
    if (b.rate_hz < 0.0 || b.rate_hz > kMaxTelemetryRateHz)
        r.fail("must be between 0 and " + std::to_string(static_cast<int>(kMaxTelemetryRateHz)) +
               ", got " + r.value().dump());
}

void readBody(const JsonCursor& c, PoseSet& b) {
    c.rejectUnknownKeys({"type", "id", "x", "y", "theta"});
    b.x = c.requireNumber("x");
    b.y = c.requireNumber("y");
    b.theta = c.requireNumber("theta");
}
void readBody(const JsonCursor& c, SimPlace& b) {
    c.rejectUnknownKeys({"type", "id", "x", "y", "theta"});
    b.x = c.requireNumber("x");
    b.y = c.requireNumber("y");
    b.theta = c.requireNumber("theta");
}

// --- Request bodies: serialization.

void writeBody(Json& j, const Hello& b) {
    j["protocol"] = b.protocol;
    j["client"] = b.client;
    j["role"] = std::string(toString(b.role));
    if (b.token)
        j["token"] = *b.token;
}
void writeBody(Json& j, const LearnStart& b) {
    j["modality"] = b.modality;
    if (b.mode)
        j["mode"] = *b.mode;
}
void writeBody(Json& j, const LearnMark& b) {
    if (b.crossing)
        j["crossing"] = *b.crossing;
    if (b.observation_point)
        j["observation_point"] = *b.observation_point;
}
void writeBody(Json& j, const Teleop& b) {
    j["v"] = b.v;
    j["w"] = b.w;
}
void writeBody(Json& j, const LearnTour& b) {
    j["via"] = b.via;
}
void writeBody(Json& j, const MissionUpload& b) {
    j["mission_json"] = b.mission_json;
    j["sha256"] = b.sha256;
}
void writeBody(Json& j, const MissionGet& b) {
    j["mission_id"] = b.mission_id;
}
void writeBody(Json& j, const MissionStart& b) {
    j["mission_id"] = b.mission_id;
}
void writeBody(Json& j, const TelemetrySubscribe& b) {
    j["rate_hz"] = b.rate_hz;
}
void writeBody(Json& j, const PoseSet& b) {
    j["x"] = b.x;
    j["y"] = b.y;
    j["theta"] = b.theta;
}
void writeBody(Json& j, const SimPlace& b) {
    j["x"] = b.x;
    j["y"] = b.y;
    j["theta"] = b.theta;
}
// Bodies without fields.
template <class T> void writeBody(Json&, const T&) {}

template <class T> RequestBody parseBodyAs(const JsonCursor& c) {
    T body;
    readBody(c, body);
    return body;
}

using BodyParser = RequestBody (*)(const JsonCursor&);
struct BodyEntry {
    std::string_view type;
    BodyParser parse;
};

template <std::size_t... I> constexpr auto makeBodyTable(std::index_sequence<I...>) {
    return std::array<BodyEntry, sizeof...(I)>{
        {{std::variant_alternative_t<I, RequestBody>::kType,
          &parseBodyAs<std::variant_alternative_t<I, RequestBody>>}...}};
}

constexpr auto kBodyTable =
    makeBodyTable(std::make_index_sequence<std::variant_size_v<RequestBody>>{});

// --- Shared pieces of replies and events.

Json poseJson(const Pose& p) {
    return Json{{"x", p.x}, {"y", p.y}, {"theta", p.theta}};
}

Pose readPose(const JsonCursor& c) {
    c.expectObject();
    return Pose{c.requireNumber("x"), c.requireNumber("y"), c.requireNumber("theta")};
}

Json missionJson(const std::optional<MissionProgress>& m) {
    if (!m)
        return nullptr;
    return Json{{"id", m->id}, {"step", m->step}, {"progress", m->progress}};
}

std::optional<MissionProgress> readMission(const JsonCursor& c, std::string_view key) {
    const auto m = presentChild(c, key);
    if (!m)
        return std::nullopt;
    m->expectObject();
    MissionProgress out;
    out.id = m->requireString("id");
    const JsonCursor step = m->child("step");
    out.step = step.integer();
    if (out.step < 0)
        step.fail("must be >= 0, got " + step.value().dump());
    out.progress = m->requireNumber("progress");
    return out;
}

// Builds the message object: `head` members first, then `fields`, refusing reserved keys.
Json merged(Json head, const Json& fields, std::initializer_list<std::string_view> reserved,
            const char* who) {
    if (!fields.is_object())
        throw std::invalid_argument(std::string(who) + ": fields must be a JSON object");
    for (auto it = fields.begin(); it != fields.end(); ++it) {
        if (std::find(reserved.begin(), reserved.end(), it.key()) != reserved.end())
            throw std::invalid_argument(std::string(who) + ": field \"" + it.key() +
                                        "\" is reserved");
        head[it.key()] = it.value();
    }
    return head;
}

// --- Events.

Json eventJson(const TelemetryEvent& e) {
    Json j{{"t", e.t},
           {"state", std::string(toString(e.state))},
           {"pose", poseJson(e.pose)},
           {"velocity", Json{{"v", e.velocity.v}, {"w", e.velocity.w}}},
           {"mission", missionJson(e.mission)}};
    if (e.truth_pose)
        j["truth_pose"] = poseJson(*e.truth_pose);
    if (e.corrections)
        j["corrections"] = *e.corrections;
    if (e.pose_error_m)
        j["pose_error_m"] = *e.pose_error_m;
    if (e.topo) {
        const auto wire = [](const TopoWireState& s) {
            return Json{{"branch", s.branch}, {"toward", s.toward}};
        };
        Json belief = Json::array();
        for (const auto& [s, p] : e.topo->belief)
            belief.push_back({{"branch", s.branch}, {"toward", s.toward}, {"p", p}});
        j["topo"] = {{"state", e.topo->state ? wire(*e.topo->state) : Json(nullptr)},
                     {"belief", belief}};
    }
    return j;
}
Json eventJson(const MissionEvent& e) {
    Json j{{"id", e.id}, {"state", std::string(toString(e.state))}};
    if (!e.reason.empty())
        j["reason"] = e.reason;
    if (e.waypoint)
        j["waypoint"] = *e.waypoint;
    return j;
}
Json eventJson(const LearnEvent& e) {
    Json j{{"state", e.state}};
    if (e.details.is_object())
        for (auto it = e.details.begin(); it != e.details.end(); ++it)
            if (it.key() != "type" && it.key() != "state")
                j[it.key()] = it.value();
    return j;
}
Json eventJson(const LogEvent& e) {
    return Json{{"level", std::string(toString(e.level))}, {"message", e.message}};
}

TelemetryEvent readTelemetry(const JsonCursor& c) {
    TelemetryEvent e;
    e.t = c.requireNumber("t");
    e.state = requireEnum<RobotState>(c, "state", kRobotStateNames);
    e.pose = readPose(c.child("pose"));
    const JsonCursor v = c.requireObject("velocity");
    e.velocity = Velocity{v.requireNumber("v"), v.requireNumber("w")};
    e.mission = readMission(c, "mission");
    if (const auto tp = presentChild(c, "truth_pose"))
        e.truth_pose = readPose(*tp);
    if (const auto n = presentChild(c, "corrections")) {
        e.corrections = n->integer();
        if (*e.corrections < 0)
            n->fail("must be >= 0, got " + n->value().dump());
    }
    if (const auto n = presentChild(c, "pose_error_m")) {
        e.pose_error_m = n->number();
        if (*e.pose_error_m < 0)
            n->fail("must be >= 0, got " + n->value().dump());
    }
    if (const auto topo = presentChild(c, "topo")) {
        topo->expectObject();
        const auto read = [](const JsonCursor& s) {
            s.expectObject();
            const TopoWireState w{s.requireInteger("branch"), s.requireInteger("toward")};
            if (w.branch < 0 || (w.toward != 0 && w.toward != 1))
                s.fail("expected a branch >= 0 and toward 0 or 1");
            return w;
        };
        TopoTelemetry t;
        if (const auto st = presentChild(*topo, "state"))
            t.state = read(*st);
        for (const JsonCursor& b : topo->requireArray("belief").items())
            t.belief.emplace_back(read(b), b.requireNumber("p"));
        e.topo = t;
    }
    return e;
}

MissionEvent readMissionEvent(const JsonCursor& c) {
    MissionEvent e;
    e.id = c.requireString("id");
    e.state = requireEnum<MissionState>(c, "state", kMissionStateNames);
    if (const auto r = presentChild(c, "reason"))
        e.reason = r->string();
    if (const auto w = presentChild(c, "waypoint")) {
        e.waypoint = w->integer();
        if (*e.waypoint < 0)
            w->fail("must be >= 0, got " + w->value().dump());
    }
    return e;
}

LearnEvent readLearnEvent(const JsonCursor& c) {
    LearnEvent e;
    e.state = c.requireNonEmptyString("state");
    for (auto it = c.value().begin(); it != c.value().end(); ++it)
        if (it.key() != "type" && it.key() != "state")
            e.details[it.key()] = it.value();
    return e;
}

LogEvent readLogEvent(const JsonCursor& c) {
    LogEvent e;
    e.level = requireEnum<LogLevel>(c, "level", kLogLevelNames);
    e.message = c.requireString("message");
    return e;
}

Reply readReply(const JsonCursor& c) {
    Reply r;
    const JsonCursor re = c.child("re");
    if (!re.value().is_null())
        r.re = re.integer();
    r.ok = c.requireBool("ok");
    if (!r.ok) {
        const JsonCursor e = c.requireObject("error");
        r.error = ErrorInfo{e.requireNonEmptyString("code"), e.requireString("message")};
    }
    for (auto it = c.value().begin(); it != c.value().end(); ++it)
        if (it.key() != "type" && it.key() != "re" && it.key() != "ok" && it.key() != "error")
            r.fields[it.key()] = it.value();
    return r;
}

std::string what(const InputError& e) {
    return e.what();
}

} // namespace

// --- Enums.

std::string_view toString(Role role) {
    return kRoleNames[static_cast<std::size_t>(role)];
}
std::string_view toString(RobotState state) {
    return kRobotStateNames[static_cast<std::size_t>(state)];
}
std::string_view toString(MissionState state) {
    return kMissionStateNames[static_cast<std::size_t>(state)];
}
std::string_view toString(LogLevel level) {
    return kLogLevelNames[static_cast<std::size_t>(level)];
}
std::optional<Role> roleFromString(std::string_view s) {
    return lookup<Role>(kRoleNames, s);
}
std::optional<RobotState> robotStateFromString(std::string_view s) {
    return lookup<RobotState>(kRobotStateNames, s);
}
std::optional<MissionState> missionStateFromString(std::string_view s) {
    return lookup<MissionState>(kMissionStateNames, s);
}
std::optional<LogLevel> logLevelFromString(std::string_view s) {
    return lookup<LogLevel>(kLogLevelNames, s);
}

// --- Requests.

std::string_view requestType(const RequestBody& body) {
    return std::visit([](const auto& b) { return std::decay_t<decltype(b)>::kType; }, body);
}

bool isCommand(const RequestBody& body) {
    return std::visit([](const auto& b) { return std::decay_t<decltype(b)>::kCommand; }, body);
}

RequestParse parseRequest(const std::string& payload) {
    Json doc;
    try {
        doc = parseOrderedJsonText(payload, "request");
    } catch (const InputError& e) {
        return ProtocolError{std::string(errc::kBadJson), what(e), std::nullopt};
    }
    const JsonCursor root(doc, "request");
    std::int64_t id = 0;
    try {
        id = root.requireInteger("id");
    } catch (const InputError& e) {
        return ProtocolError{std::string(errc::kBadRequest), what(e), std::nullopt};
    }
    std::string type;
    try {
        type = root.requireNonEmptyString("type");
    } catch (const InputError& e) {
        return ProtocolError{std::string(errc::kBadRequest), what(e), id};
    }
    const auto entry = std::find_if(kBodyTable.begin(), kBodyTable.end(),
                                    [&](const BodyEntry& b) { return b.type == type; });
    if (entry == kBodyTable.end())
        return ProtocolError{
            std::string(errc::kUnknownType),
            what(InputError("request", "/type", "unknown request type " + Json(type).dump())), id};
    try {
        return Request{id, entry->parse(JsonCursor(doc, type))};
    } catch (const InputError& e) {
        return ProtocolError{std::string(errc::kBadRequest), what(e), id};
    }
}

std::string serializeRequest(std::int64_t id, const RequestBody& body) {
    Json j{{"type", std::string(requestType(body))}, {"id", id}};
    std::visit([&j](const auto& b) { writeBody(j, b); }, body);
    return dumpJson(j);
}

std::string serializeRequest(const Request& request) {
    return serializeRequest(request.id, request.body);
}

std::optional<ProtocolError> verifyMissionUpload(const std::string& missionJson,
                                                 const std::string& digestHex) {
    const std::string actual = sha256Hex(missionJson);
    if (lowercase(digestHex) == actual)
        return std::nullopt;
    return ProtocolError{
        std::string(errc::kChecksum),
        what(InputError("mission.upload", "/sha256",
                        "does not match mission_json (its SHA-256 is " + actual + ")")),
        std::nullopt};
}

std::optional<ProtocolError> verifyMissionUpload(const MissionUpload& upload) {
    return verifyMissionUpload(upload.mission_json, upload.sha256);
}

// --- Replies.

std::string makeReply(std::int64_t id, const nlohmann::ordered_json& fields) {
    return dumpJson(merged(Json{{"type", "reply"}, {"re", id}, {"ok", true}}, fields,
                           {"type", "re", "ok", "error"}, "makeReply"));
}

std::string makeError(std::optional<std::int64_t> id, std::string_view code,
                      const std::string& message) {
    Json j{{"type", "reply"}, {"re", nullptr}, {"ok", false}};
    if (id)
        j["re"] = *id;
    j["error"] = Json{{"code", std::string(code)}, {"message", message}};
    return dumpJson(j);
}

std::string makeError(const ProtocolError& error) {
    return makeError(error.id, error.code, error.message);
}

nlohmann::ordered_json toFields(const HelloReply& r) {
    return Json{{"protocol", r.protocol},
                {"server", r.server},
                {"role", std::string(toString(r.role))},
                {"simulation", r.simulation}};
}

nlohmann::ordered_json toFields(const StatusReply& r) {
    return Json{{"state", std::string(toString(r.state))},
                {"pose", poseJson(r.pose)},
                {"map_id", r.map_id ? Json(*r.map_id) : Json(nullptr)},
                {"mission", missionJson(r.mission)}};
}

nlohmann::ordered_json toFields(const LearnStopReply& r) {
    return Json{{"map_id", r.map_id}};
}
nlohmann::ordered_json toFields(const MapGetReply& r) {
    if (!r.marker_map.is_null())
        return Json{{"marker_map", r.marker_map}};
    if (!r.topo_map.is_null())
        return Json{{"topo_map", r.topo_map}};
    return Json{{"map", r.map}};
}
nlohmann::ordered_json toFields(const LearnMarkReply& r) {
    Json rejected = Json::array();
    for (const auto& x : r.rejected)
        rejected.push_back({{"label", x.label}, {"reason", x.reason}});
    return Json{{"observation_point", r.observation_point},
                {"codes", r.codes},
                {"rejected", rejected},
                {"added", r.added},
                {"images", r.images},
                {"global_maps", r.global_maps}};
}
nlohmann::ordered_json toFields(const MissionUploadReply& r) {
    return Json{{"mission_id", r.mission_id}};
}
nlohmann::ordered_json toFields(const MissionGetReply& r) {
    return Json{
        {"mission_id", r.mission_id}, {"mission_json", r.mission_json}, {"sha256", r.sha256}};
}

HelloReply parseHelloReply(const nlohmann::ordered_json& fields) {
    const JsonCursor c(fields, "hello reply");
    c.expectObject();
    HelloReply r;
    r.protocol = c.requireInteger("protocol");
    r.server = c.requireString("server");
    r.role = requireEnum<Role>(c, "role", kRoleNames);
    r.simulation = c.optionalBool("simulation", false);
    return r;
}

StatusReply parseStatusReply(const nlohmann::ordered_json& fields) {
    const JsonCursor c(fields, "status reply");
    c.expectObject();
    StatusReply r;
    r.state = requireEnum<RobotState>(c, "state", kRobotStateNames);
    r.pose = readPose(c.child("pose"));
    if (const auto m = presentChild(c, "map_id"))
        r.map_id = m->string();
    r.mission = readMission(c, "mission");
    return r;
}

LearnStopReply parseLearnStopReply(const nlohmann::ordered_json& fields) {
    const JsonCursor c(fields, "learn.stop reply");
    c.expectObject();
    return LearnStopReply{c.requireNonEmptyString("map_id")};
}

MapGetReply parseMapGetReply(const nlohmann::ordered_json& fields) {
    const JsonCursor c(fields, "map.get reply");
    c.expectObject();
    const auto map = presentChild(c, "map");
    const auto markers = presentChild(c, "marker_map");
    const auto topo = presentChild(c, "topo_map");
    if (int(bool(map)) + int(bool(markers)) + int(bool(topo)) > 1)
        c.fail("expected one of \"map\", \"marker_map\", \"topo_map\"");
    if (markers)
        return MapGetReply{nullptr, c.requireObject("marker_map").value(), nullptr};
    if (topo)
        return MapGetReply{nullptr, nullptr, c.requireObject("topo_map").value()};
    return MapGetReply{c.requireObject("map").value(), nullptr, nullptr};
}

LearnMarkReply parseLearnMarkReply(const nlohmann::ordered_json& fields) {
    const JsonCursor c(fields, "learn.mark reply");
    c.expectObject();
    LearnMarkReply r;
    r.observation_point = c.requireNonEmptyString("observation_point");
    for (const JsonCursor& item : c.requireArray("codes").items())
        r.codes.push_back(item.string());
    if (const auto rej = c.optionalArray("rejected"))
        for (const JsonCursor& item : rej->items()) {
            item.expectObject();
            r.rejected.push_back({item.requireString("label"), item.requireString("reason")});
        }
    r.added = c.optionalBool("added", true);
    r.images = c.optionalInteger("images", 0);
    r.global_maps = c.optionalInteger("global_maps", 0);
    return r;
}

MissionUploadReply parseMissionUploadReply(const nlohmann::ordered_json& fields) {
    const JsonCursor c(fields, "mission.upload reply");
    c.expectObject();
    return MissionUploadReply{c.requireNonEmptyString("mission_id")};
}

MissionGetReply parseMissionGetReply(const nlohmann::ordered_json& fields) {
    const JsonCursor c(fields, "mission.get reply");
    c.expectObject();
    MissionGetReply r;
    r.mission_id = c.requireNonEmptyString("mission_id");
    r.mission_json = c.requireNonEmptyString("mission_json");
    r.sha256 = requireDigest(c, "sha256");
    return r;
}

// --- Events.

std::string makeEvent(std::string_view type, const nlohmann::ordered_json& fields) {
    if (type.substr(0, 6) != "event." || type.size() == 6)
        throw std::invalid_argument("makeEvent: type \"" + std::string(type) +
                                    "\" does not start with \"event.\"");
    return dumpJson(merged(Json{{"type", std::string(type)}}, fields, {"type"}, "makeEvent"));
}

std::string_view eventType(const Event& event) {
    return std::visit([](const auto& e) { return std::decay_t<decltype(e)>::kType; }, event);
}

std::string serializeEvent(const Event& event) {
    return std::visit([](const auto& e) { return makeEvent(e.kType, eventJson(e)); }, event);
}

// --- What a client receives.

ServerMessageParse parseServerMessage(const std::string& payload) {
    Json doc;
    try {
        doc = parseOrderedJsonText(payload, "message");
    } catch (const InputError& e) {
        return ProtocolError{std::string(errc::kBadJson), what(e), std::nullopt};
    }
    std::string type;
    try {
        type = JsonCursor(doc, "message").requireNonEmptyString("type");
    } catch (const InputError& e) {
        return ProtocolError{std::string(errc::kBadRequest), what(e), std::nullopt};
    }
    try {
        const JsonCursor c(doc, type);
        if (type == "reply")
            return readReply(c);
        if (type == TelemetryEvent::kType)
            return Event{readTelemetry(c)};
        if (type == MissionEvent::kType)
            return Event{readMissionEvent(c)};
        if (type == LearnEvent::kType)
            return Event{readLearnEvent(c)};
        if (type == LogEvent::kType)
            return Event{readLogEvent(c)};
    } catch (const InputError& e) {
        return ProtocolError{std::string(errc::kBadRequest), what(e), std::nullopt};
    }
    return ProtocolError{
        std::string(errc::kUnknownType),
        what(InputError("message", "/type", "unknown message type " + Json(type).dump())),
        std::nullopt};
}

} // namespace waymark::protocol
