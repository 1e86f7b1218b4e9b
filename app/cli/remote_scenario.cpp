#include "remote_scenario.hpp"

#include "base/sha256.hpp"
#include "eval/route_from_via.hpp"
#include "lights/loop_closing.hpp"
#include "protocol/learn_events.hpp"
#include "route/route_conversion.hpp"

#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

namespace waymark::cli {

RobotMap learnLightsOnRobot(RobotClient& robot, const std::vector<std::string>& tour) {
    namespace p = protocol;
    robot.request(p::LearnStart{"lights", {}});
    robot.request(p::LearnTour{tour});
    robot.waitEvent([](const p::Event& e) {
        const auto* learn = std::get_if<p::LearnEvent>(&e);
        return learn && learn->state == protocol::kLearnTourDone;
    });
    robot.request(p::LearnStop{});
    const p::MapGetReply got = p::parseMapGetReply(robot.request(p::MapGet{}).fields);
    if (got.map.is_null())
        throw std::runtime_error("map.get: the robot holds no lights map after learning");
    return parseRobotMap(got.map, "map.get");
}

ScenarioOutcome runScenarioOnRobot(const Scenario& scenario, RobotClient& robot,
                                   const ProgressFn& progress,
                                   const std::optional<std::string>& token) {
    using json = nlohmann::ordered_json;
    namespace p = protocol;
    ScenarioOutcome out;
    robot.request(p::Hello{p::kProtocolVersion, "waymark-cli", p::Role::Controller, token});
    if (progress)
        progress(0.0, "learning on the robot");
    out.learning.map = learnLightsOnRobot(robot, scenario.learn.tour);
    const RobotMap& map = out.learning.map;

    double distance = 0;
    for (size_t i = 1; i < map.trajectory.size(); ++i)
        distance += (map.trajectory[i].pose.t - map.trajectory[i - 1].pose.t).norm();
    int falseDetections = 0;
    for (const auto& l : map.lights)
        if (!l.truth)
            ++falseDetections;
    out.report["scenario"] = scenario.name;
    out.report["modality"] = scenario.modality;
    out.report["robot"] = "remote";
    out.report["learning"] = {{"distance_m", distance},
                              {"light_instances", map.lights.size()},
                              {"world_lights_passed", nullptr},
                              {"false_detections", falseDetections},
                              {"missed_lights", nullptr}};

    const auto t0 = std::chrono::steady_clock::now();
    out.user_map = closeLoops(map, cyclesFromCrossings(map));
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.user_map_figures = evaluateUserMap(out.user_map, scenario.world, ms);
    out.report["user_map"] = toJson(out.user_map_figures);

    // The robot does not send the true pose of each row: offsets of point items are placed
    // with the records' orientations instead (routeFromVia with no rows).
    const std::vector<Pose2> rows;
    auto& routes = out.report["routes"] = json::array();
    for (const auto& sr : scenario.routes) {
        if (progress)
            progress(0.0, "route \"" + sr.name + "\" on the robot");
        ConvertedRoute cr;
        cr.route = routeFromVia(sr, scenario.world, map, out.user_map, rows);
        cr.mission = convertRoute(cr.route, map, out.user_map);
        const Eigen::Vector2d start = viaPoint(sr.via[0], scenario.world),
                              toward = viaPoint(sr.via[1], scenario.world);
        const Eigen::Vector2d goal = viaPoint(sr.via.back(), scenario.world);
        robot.request(p::SimPlace{start.x(), start.y(),
                                  std::atan2((toward - start).y(), (toward - start).x())});
        const auto& first = std::get<SegmentStep>(cr.mission.steps.front());
        robot.request(
            p::PoseSet{first.from.x(), first.from.y(),
                       std::atan2((first.to - first.from).y(), (first.to - first.from).x())});
        const std::string text = missionToJson(cr.mission).dump();
        const std::string id = p::parseMissionUploadReply(
                                   robot.request(p::MissionUpload{text, sha256Hex(text)}).fields)
                                   .mission_id;
        robot.request(p::TelemetrySubscribe{2});
        robot.request(p::MissionStart{id});
        const p::Event end = robot.waitEvent([&](const p::Event& e) {
            const auto* m = std::get_if<p::MissionEvent>(&e);
            return m && m->id == id && m->state != p::MissionState::Running;
        });
        robot.request(p::TelemetrySubscribe{50});
        const p::Event tel = robot.waitEvent(
            [](const p::Event& e) { return std::holds_alternative<p::TelemetryEvent>(e); });
        robot.request(p::TelemetrySubscribe{0});
        cr.with.end_state = std::string(p::toString(std::get<p::MissionEvent>(end).state));
        const auto& telemetry = std::get<p::TelemetryEvent>(tel);
        if (telemetry.truth_pose)
            cr.with.arrival_error_m =
                (Eigen::Vector2d(telemetry.truth_pose->x, telemetry.truth_pose->y) - goal).norm();
        cr.with.corrections = static_cast<int>(telemetry.corrections.value_or(0));
        cr.with.reached = cr.with.end_state == "done" && cr.with.arrival_error_m <= 0.5;
        routes.push_back(routeReport(sr.name, cr, false, false));
        out.routes.push_back(std::move(cr));
    }
    return out;
}

} // namespace waymark::cli
