#include "eval/learning_run.hpp"

#include "robot/lights_modality.hpp"
#include "robot/robot_runtime.hpp"
#include "sim/corridor_graph.hpp"
#include "sim/sim_backend.hpp"

#include <map>
#include <stdexcept>

namespace waymark {

LearningRun runLearningSimulation(const Scenario& scenario, const SimulationSettings& settings,
                                  const ProgressFn& progress) {
    LearningRun run;
    run.walk = expandWalk(scenario.world, scenario.learn.tour);
    double walkLength = 0;
    for (size_t i = 1; i < run.walk.size(); ++i)
        walkLength +=
            (scenario.world.nodes.at(run.walk[i]) - scenario.world.nodes.at(run.walk[i - 1]))
                .norm();

    // The same runtime the daemon runs, on the simulated robot: learning here is what it is there.
    auto backend = std::make_unique<SimBackend>(scenario, scenario.seed, settings.camera);
    SimBackend* sim = backend.get();
    RuntimeConfig config;
    config.dt = settings.dt;
    config.camera_period = settings.camera_period;
    config.builder = settings.builder;
    config.seed = scenario.seed;
    RobotRuntime runtime(std::move(backend), config);
    if (auto e = runtime.startLearning("lights"))
        throw std::runtime_error(e->message);
    if (auto e = runtime.startTour(scenario.learn.tour))
        throw std::runtime_error(e->message);

    const double maxTime =
        3.0 * (walkLength / scenario.robot.speed + run.walk.size() * 60.0) + 60.0;
    int lastPct = -1;
    while (runtime.tourRunning()) {
        runtime.tick();
        if (runtime.time() > maxTime)
            throw std::runtime_error("learning tour did not finish in simulated time (stuck?)");
        if (progress && walkLength > 0) {
            const int pct =
                std::min(99, static_cast<int>(100.0 * sim->distanceTravelled() / walkLength));
            if (pct != lastPct) {
                lastPct = pct;
                progress(pct / 100.0,
                         "learning: " + std::to_string(static_cast<int>(sim->distanceTravelled())) +
                             " of " + std::to_string(static_cast<int>(walkLength)) + " m");
            }
        }
    }
    // One more camera period so the label given at the last node lands on its light.
    for (double t = 0; t <= config.camera_period + config.dt; t += config.dt)
        runtime.tick();
    std::string mapId;
    if (auto e = runtime.stopLearning(mapId))
        throw std::runtime_error(e->message);
    run.map = *runtime.modality<LightsModality>().map();
    for (const auto& row : run.map.trajectory)
        run.truth_rows.push_back(sim->truePoseAt(row.t));
    run.world_lights_passed = sim->worldLightsPassed();
    run.distance_m = sim->distanceTravelled();
    run.duration_s = runtime.time();
    if (progress)
        progress(1.0, "learning: done");
    return run;
}

} // namespace waymark
