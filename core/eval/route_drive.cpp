#include "eval/route_drive.hpp"

#include "base/sha256.hpp"
#include "eval/route_from_via.hpp"
#include "robot/lights_modality.hpp"
#include "robot/robot_runtime.hpp"
#include "sim/light_faults.hpp"
#include "sim/local_pose_error.hpp"
#include "sim/sim_backend.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace waymark {

RouteDriveResult driveMissionInSimulation(const Scenario& scenario, const RobotMap& map,
                                          const Mission& mission, const ScenarioRoute& route,
                                          bool corrections, unsigned seed,
                                          const std::set<std::string>& darkLights,
                                          const SimulationSettings& settings) {
    if (route.via.size() < 2)
        throw std::invalid_argument("a route needs two via items");
    const Eigen::Vector2d start = viaPoint(route.via[0], scenario.world);
    const Eigen::Vector2d toward = viaPoint(route.via[1], scenario.world);
    const Eigen::Vector2d goal = viaPoint(route.via.back(), scenario.world);

    auto backend = std::make_unique<SimBackend>(scenario, seed, settings.camera);
    SimBackend* sim = backend.get();
    sim->setLightsOff(darkLights);
    sim->place(Pose2(start, std::atan2((toward - start).y(), (toward - start).x())));
    RuntimeConfig config;
    config.dt = settings.dt;
    config.camera_period = settings.camera_period;
    config.builder = settings.builder;
    config.seed = seed;
    config.nav.corrections = corrections;
    config.nav.tracker.speed = scenario.robot.speed;
    RobotRuntime runtime(std::move(backend), config);
    runtime.installMap<LightsModality>(map);

    const SegmentStep* first = nullptr;
    for (const auto& s : mission.steps)
        if ((first = std::get_if<SegmentStep>(&s)))
            break;
    if (!first)
        throw std::invalid_argument("mission without segments");
    const Eigen::Vector2d d = first->to - first->from;
    runtime.setPose(Pose2(first->from, std::atan2(d.y(), d.x())));

    const std::string text = missionToJson(mission).dump();
    std::string id;
    if (auto e = runtime.uploadMission(text, sha256Hex(text), id))
        throw std::runtime_error(e->message);
    if (auto e = runtime.startMission(id))
        throw std::runtime_error(e->message);

    RouteDriveResult r;
    const double t0 = runtime.time();
    const double limit = 3.0 * mission.length() / scenario.robot.speed + 120.0;
    r.end_state = "timeout";
    bool running = true;
    while (running && runtime.time() - t0 < limit) {
        runtime.tick();
        for (const auto& event : runtime.takeEvents()) {
            const auto* ev = std::get_if<protocol::MissionEvent>(&event);
            if (!ev)
                continue;
            if (ev->waypoint) {
                const std::int64_t k = *ev->waypoint;
                if (k >= 0 && static_cast<size_t>(k) < route.via.size()) {
                    const Eigen::Vector2d w =
                        viaPoint(route.via[static_cast<size_t>(k)], scenario.world);
                    r.max_waypoint_error_m =
                        std::max(r.max_waypoint_error_m, (sim->truePose().t - w).norm());
                }
            }
            if (ev->state != protocol::MissionState::Running) {
                r.end_state = std::string(protocol::toString(ev->state));
                running = false;
            }
        }
    }
    r.duration_s = runtime.time() - t0;
    // Ground truth beside each navigation event: what a failure needs to be read.
    const World lit = withLightsOff(scenario.world, darkLights);
    for (const NavTraceEvent& e : runtime.modality<LightsModality>().navTrace()) {
        const Pose2 truth = sim->truePoseAt(e.t);
        const RobotMapLight* rec = map.findLight(e.record);
        std::optional<std::string> under;
        double best = 2.0; // m: a light further from the camera axis is out of view
        for (const auto& l : lit.lights)
            if (const double dist = (Eigen::Vector2d(l.x, l.y) - truth.t).norm(); dist < best)
                best = dist, under = l.id;
        nlohmann::ordered_json j{{"t", e.t - t0}, {"kind", e.kind}, {"record", e.record}};
        j["record_truth"] = rec && rec->truth ? nlohmann::ordered_json(*rec->truth) : nullptr;
        j["world_light"] = under ? nlohmann::ordered_json(*under) : nullptr;
        if (!e.runner_up.empty())
            j["runner_up"] = e.runner_up;
        j["since_fix_m"] = e.since_fix_m;
        j["gate_m"] = e.gate_m;
        j["offset_m"] =
            e.measured ? nlohmann::ordered_json((e.measured->t - e.estimate.t).norm()) : nullptr;
        j["gate_rad"] = e.gate_rad;
        j["heading_offset_rad"] =
            e.measured
                ? nlohmann::ordered_json(std::abs(angleDiff(e.measured->theta, e.estimate.theta)))
                : nullptr;
        // In the chart the estimate is in: a correction's record, else the anchor's (the
        // nearest record may be another pass's, the sought one is still a light ahead).
        const RobotMapLight* chart =
            e.kind.rfind("corrected", 0) == 0 ? rec : map.findLight(e.chart);
        const auto err = localPoseError(e.estimate, truth, map, scenario.world, chart);
        j["pose_error_m"] = err ? nlohmann::ordered_json(*err) : nullptr;
        if (!e.reason.empty())
            j["reason"] = e.reason;
        if (e.kind == "corrected" && rec && rec->truth && under && *rec->truth != *under)
            ++r.wrong_corrections;
        if (e.kind == "rejected")
            ++r.rejected;
        if (e.kind == "passed")
            ++r.passed_unseen;
        r.events.push_back(std::move(j));
    }
    r.corrections = runtime.corrections();
    r.arrival_error_m = (sim->truePose().t - goal).norm();
    r.reached = r.end_state == "done" && r.arrival_error_m <= 0.5;
    return r;
}

} // namespace waymark
