#include "vda5050/vda_messages.hpp"

#include <cstdio>
#include <ctime>

namespace waymark::vda {

using json = nlohmann::ordered_json;

std::string topicLevelProblem(const std::string& level) {
    if (level.empty())
        return "is empty";
    for (char c : level) {
        const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                        (c >= '0' && c <= '9') || c == '_' || c == '.' || c == ':' || c == '-';
        if (!ok)
            return std::string("holds '") + c + "' (allowed: A-Z a-z 0-9 _ . : -)";
    }
    return "";
}

std::string topicOf(const VehicleId& id, const std::string& subtopic) {
    return id.interface_name + "/v2/" + id.manufacturer + "/" + id.serial_number + "/" + subtopic;
}

std::string isoTimestamp(std::chrono::system_clock::time_point t) {
    using namespace std::chrono;
    const auto ms = duration_cast<milliseconds>(t.time_since_epoch()).count();
    const std::time_t s = static_cast<std::time_t>(ms / 1000);
    std::tm tm{};
    gmtime_r(&s, &tm);
    char buf[40];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                  tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, int(ms % 1000));
    return buf;
}

json HeaderCounter::next(const std::string& subtopic, std::chrono::system_clock::time_point now) {
    const std::uint32_t n = counts_[subtopic]++;
    return {{"headerId", n},
            {"timestamp", isoTimestamp(now)},
            {"version", kVdaVersion},
            {"manufacturer", id_.manufacturer},
            {"serialNumber", id_.serial_number}};
}

json connectionMessage(json header, const std::string& state) {
    header["connectionState"] = state;
    return header;
}

namespace {

json positionJson(const RobotView& robot) {
    const Pose2 p = robot.pose_on_user_map.value_or(Pose2());
    return {{"x", p.x()},
            {"y", p.y()},
            {"theta", wrapAngle(p.theta)},
            {"mapId", robot.map_id},
            {"positionInitialized", robot.pose_on_user_map.has_value()},
            {"localizationScore", robot.pose_on_user_map ? 1.0 : 0.0}};
}

json velocityJson(const RobotView& robot) {
    return {{"vx", robot.vx}, {"vy", 0.0}, {"omega", robot.omega}};
}

} // namespace

json stateMessage(json header, const OrderBook& book, const RobotView& robot,
                  const std::vector<ActionState>& actions, const std::vector<VdaError>& errors) {
    json& s = header;
    s["orderId"] = book.orderId();
    s["orderUpdateId"] = book.orderUpdateId();
    s["lastNodeId"] = book.lastNodeId();
    s["lastNodeSequenceId"] = book.lastNodeSequenceId();
    s["driving"] = robot.driving;
    s["paused"] = robot.paused;
    s["newBaseRequest"] = false;
    s["operatingMode"] = robot.connected ? "AUTOMATIC" : "SERVICE";
    s["nodeStates"] = book.nodeStates();
    s["edgeStates"] = book.edgeStates();
    if (!robot.map_id.empty())
        s["agvPosition"] = positionJson(robot);
    s["velocity"] = velocityJson(robot);
    s["loads"] = json::array();
    auto& as = s["actionStates"] = json::array();
    for (const auto& a : actions) {
        json j = {{"actionId", a.id}, {"actionType", a.type}, {"actionStatus", a.status}};
        if (!a.result.empty())
            j["resultDescription"] = a.result;
        as.push_back(std::move(j));
    }
    // A Waymark robot reports no battery (the simulated one has none): full and not charging.
    s["batteryState"] = {{"batteryCharge", 100.0}, {"charging", false}};
    auto& es = s["errors"] = json::array();
    for (const auto& e : errors)
        es.push_back(errorToJson(e));
    s["information"] = json::array();
    s["safetyState"] = {{"eStop", robot.estop ? "REMOTE" : "NONE"}, {"fieldViolation", false}};
    return s;
}

json visualizationMessage(json header, const RobotView& robot) {
    if (!robot.map_id.empty())
        header["agvPosition"] = positionJson(robot);
    header["velocity"] = velocityJson(robot);
    return header;
}

const std::vector<std::string>& supportedInstantActions() {
    static const std::vector<std::string> names = {"cancelOrder", "startPause", "stopPause",
                                                   "stateRequest", "factsheetRequest"};
    return names;
}

json factsheetMessage(json header, double speedMax) {
    json& f = header;
    f["typeSpecification"] = {
        {"seriesName", "Waymark"},
        {"seriesDescription", "a robot that localizes on ceiling lights (waymarkd)"},
        {"agvKinematic", "DIFF"},
        {"agvClass", "CARRIER"},
        {"maxLoadMass", 0.0},
        {"localizationTypes", {"NATURAL"}},
        {"navigationTypes", {"AUTONOMOUS"}}};
    f["physicalParameters"] = {{"speedMin", 0.0},        {"speedMax", speedMax},
                               {"accelerationMax", 0.5}, {"decelerationMax", 0.5},
                               {"heightMin", 0.0},       {"heightMax", 0.5},
                               {"width", 0.45},          {"length", 0.55}};
    f["protocolLimits"] = {{"maxStringLens", json::object()},
                           {"maxArrayLens", json::object()},
                           {"timing",
                            {{"minOrderInterval", 0.1},
                             {"minStateInterval", 0.1},
                             {"defaultStateInterval", 30.0},
                             {"visualizationInterval", 1.0}}}};
    auto actions = json::array();
    for (const auto& a : supportedInstantActions())
        actions.push_back({{"actionType", a}, {"actionScopes", {"INSTANT"}}});
    f["protocolFeatures"] = {
        {"optionalParameters",
         {{{"parameter", "order.nodes.nodePosition"}, {"support", "REQUIRED"}}}},
        {"agvActions", actions}};
    f["agvGeometry"] = json::object();
    f["loadSpecification"] = json::object();
    return f;
}

} // namespace waymark::vda
