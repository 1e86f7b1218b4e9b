#include "sim/learning_run.hpp"

#include "sim/autopilot.hpp"
#include "sim/corridor_graph.hpp"
#include "sim/diff_drive.hpp"

#include <map>
#include <optional>
#include <stdexcept>

namespace waymark {

std::set<std::string> crossingNodes(const World& world, const std::vector<std::string>& walk) {
    std::map<std::string, int> visits;
    for (const auto& n : walk) ++visits[n];
    std::set<std::string> out;
    for (const auto& [node, count] : visits)
        if (count > 1 || world.neighbours(node).size() >= 3) out.insert(node);
    return out;
}

LearningRun runLearningSimulation(const Scenario& scenario, const SimulationSettings& settings,
                                  const ProgressFn& progress) {
    const World& world = scenario.world;
    LearningRun run;
    run.walk = expandWalk(world, scenario.learn.tour);
    const std::set<std::string> crossings =
        scenario.learn.mark_crossings ? crossingNodes(world, run.walk) : std::set<std::string>{};

    // Independent streams for odometry noise and sensor noise, both from the scenario seed.
    DiffDriveRobot robot(scenario.robot, walkStartPose(world, run.walk), scenario.seed);
    CeilingCamera camera(settings.camera, scenario.seed * 2654435761u + 1u);
    RobotMapBuilder builder(settings.camera.intrinsics, settings.builder);
    AutopilotParams pilot;
    pilot.speed = scenario.robot.speed;
    Autopilot autopilot(world, run.walk, pilot);

    double walkLength = 0;
    for (size_t i = 1; i < run.walk.size(); ++i)
        walkLength += (world.nodes.at(run.walk[i]) - world.nodes.at(run.walk[i - 1])).norm();
    // Generous: driving plus a half turn at every node, three times over.
    const double maxTime = 3.0 * (walkLength / pilot.speed +
                                  run.walk.size() * kPi / (0.1 * pilot.max_turn_rate)) + 60.0;

    auto syncTruth = [&] {
        while (run.truth_rows.size() < builder.rowCount()) run.truth_rows.push_back(robot.truePose());
    };
    builder.addOdometry(0.0, robot.odometryPose());
    syncTruth();

    std::optional<std::string> pendingMark;
    double nextFrame = 0.0;
    int lastReported = -1;
    auto frame = [&] {
        builder.addFrame(camera.render(world, robot.truePose()));
        syncTruth();
        for (const auto& v : camera.visibleLights(world, robot.truePose()))
            if (v.inside) run.world_lights_passed.insert(v.id);
        ++run.frames;
        if (pendingMark) {
            builder.markCrossing(*pendingMark);
            pendingMark.reset();
        }
    };
    while (true) {
        if (auto node = autopilot.takeArrival(); node && crossings.count(*node)) pendingMark = node;
        if (robot.time() >= nextFrame - 1e-9) {
            frame();
            nextFrame += settings.camera_period;
        }
        if (autopilot.done() && !pendingMark) break;
        if (robot.time() > maxTime)
            throw std::runtime_error("learning tour did not finish in simulated time (stuck?)");
        const DriveCommand cmd = autopilot.update(robot.truePose());
        robot.step(cmd.v, cmd.w, settings.dt);
        builder.addOdometry(robot.time(), robot.odometryPose());
        syncTruth();
        if (progress && walkLength > 0) {
            const int pct = static_cast<int>(100.0 * autopilot.leg() / (run.walk.size() - 1));
            if (pct != lastReported) {
                lastReported = pct;
                progress(pct / 100.0, "learning: leg " + std::to_string(std::min(autopilot.leg() + 1, run.walk.size() - 1)) + "/" +
                                          std::to_string(run.walk.size() - 1));
            }
        }
    }
    run.map = builder.finish();
    run.distance_m = robot.distanceTravelled();
    run.duration_s = robot.time();
    if (progress) progress(1.0, "learning: done");
    return run;
}

} // namespace waymark
