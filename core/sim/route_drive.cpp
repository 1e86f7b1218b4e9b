#include "sim/route_drive.hpp"

#include "io/sha256.hpp"
#include "robot/robot_runtime.hpp"
#include "robot/sim_backend.hpp"
#include "sim/route_from_via.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace waymark {

RouteDriveResult driveMissionInSimulation(const Scenario& scenario, const RobotMap& map,
                                          const Mission& mission, const ScenarioRoute& route,
                                          bool corrections, unsigned seed,
                                          const SimulationSettings& settings) {
    if (route.via.size() < 2)
        throw std::invalid_argument("a route needs two via items");
    const Eigen::Vector2d start = viaPoint(route.via[0], scenario.world);
    const Eigen::Vector2d toward = viaPoint(route.via[1], scenario.world);
    const Eigen::Vector2d goal = viaPoint(route.via.back(), scenario.world);

    auto backend = std::make_unique<SimBackend>(scenario, seed, settings.camera);
    SimBackend* sim = backend.get();
    sim->place(Pose2(start, std::atan2((toward - start).y(), (toward - start).x())));
    RuntimeConfig config;
    config.dt = settings.dt;
    config.camera_period = settings.camera_period;
    config.builder = settings.builder;
    config.seed = seed;
    config.nav.corrections = corrections;
    config.nav.tracker.speed = scenario.robot.speed;
    RobotRuntime runtime(std::move(backend), config);
    runtime.setMap(map);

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
        for (const auto& ev : runtime.takeEvents()) {
            if (ev.type != "event.mission")
                continue;
            if (ev.body.contains("waypoint")) {
                const int k = ev.body["waypoint"].get<int>();
                if (k >= 0 && static_cast<size_t>(k) < route.via.size()) {
                    const Eigen::Vector2d w =
                        viaPoint(route.via[static_cast<size_t>(k)], scenario.world);
                    r.max_waypoint_error_m =
                        std::max(r.max_waypoint_error_m, (sim->truePose()->t - w).norm());
                }
            }
            const std::string state = ev.body.value("state", "");
            if (state == "done" || state == "failed" || state == "aborted") {
                r.end_state = state;
                running = false;
            }
        }
    }
    r.duration_s = runtime.time() - t0;
    r.corrections = runtime.corrections();
    r.arrival_error_m = (sim->truePose()->t - goal).norm();
    r.reached = r.end_state == "done" && r.arrival_error_m <= 0.5;
    return r;
}

} // namespace waymark
