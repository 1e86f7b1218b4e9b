#include "remote_scenario.hpp"

#include "base/sha256.hpp"
#include "lights/loop_closing.hpp"
#include "route/route_conversion.hpp"
#include "sim/route_from_via.hpp"

#include <chrono>
#include <cmath>
#include <set>

namespace waymark::cli {

ScenarioOutcome runScenarioOnRobot(const Scenario& scenario, RobotClient& robot,
                                   const ProgressFn& progress) {
    using json = nlohmann::ordered_json;
    ScenarioOutcome out;
    robot.request("hello", {{"protocol", 1}, {"client", "waymark-cli"}, {"role", "controller"}});
    if (progress)
        progress(0.0, "learning on the robot");
    robot.request("learn.start", {{"modality", scenario.modality}});
    robot.request("learn.tour", {{"via", scenario.learn.tour}});
    robot.waitEvent([](const json& e) {
        return e["type"] == "event.learn" && e.value("state", "") == "tour-done";
    });
    robot.request("learn.stop");
    const json mapJson = robot.request("map.get")["map"];
    out.learning.map = parseRobotMap(mapJson, "map.get");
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
        robot.request("sim.place",
                      {{"x", start.x()},
                       {"y", start.y()},
                       {"theta", std::atan2((toward - start).y(), (toward - start).x())}});
        const auto& first = std::get<SegmentStep>(cr.mission.steps.front());
        robot.request("pose.set", {{"x", first.from.x()},
                                   {"y", first.from.y()},
                                   {"theta", std::atan2((first.to - first.from).y(),
                                                        (first.to - first.from).x())}});
        const std::string text = missionToJson(cr.mission).dump();
        const std::string id = robot.request(
            "mission.upload", {{"mission_json", text}, {"sha256", sha256Hex(text)}})["mission_id"];
        robot.request("telemetry.subscribe", {{"rate_hz", 2}});
        robot.request("mission.start", {{"mission_id", id}});
        const json end = robot.waitEvent([&](const json& e) {
            const std::string s = e.value("state", "");
            return e["type"] == "event.mission" && e.value("id", "") == id &&
                   (s == "done" || s == "failed" || s == "aborted");
        });
        robot.request("telemetry.subscribe", {{"rate_hz", 50}});
        const json tel =
            robot.waitEvent([](const json& e) { return e["type"] == "event.telemetry"; });
        robot.request("telemetry.subscribe", {{"rate_hz", 0}});
        cr.with.end_state = end.value("state", "");
        if (tel.contains("truth_pose") && tel["truth_pose"].is_object()) {
            const Eigen::Vector2d truth(tel["truth_pose"]["x"].get<double>(),
                                        tel["truth_pose"]["y"].get<double>());
            cr.with.arrival_error_m = (truth - goal).norm();
        }
        cr.with.corrections = tel.value("corrections", 0);
        cr.with.reached = cr.with.end_state == "done" && cr.with.arrival_error_m <= 0.5;
        routes.push_back(routeReport(sr.name, cr, false, false));
        out.routes.push_back(std::move(cr));
    }
    return out;
}

} // namespace waymark::cli
