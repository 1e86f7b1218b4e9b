#include "cli_app.hpp"
#include "cli_args.hpp"

#include "eval/learning_evaluation.hpp"
#include "sim/light_truth.hpp"
#include "sim/scenario.hpp"

#include <iostream>

namespace waymark::cli {

namespace {
constexpr const char* kLearnUsage = R"(usage: waymark-cli learn SCENARIO.json -o robot-map.json

Drives the scenario's learning tour with the simulated robot (odometry drift, ceiling camera),
detects the ceiling lights and writes the robot map (format waymark-robot-map, version 1).
Simulation fills each light's "truth" with the world light it came from.
  -o FILE   where to write the robot map (written whole or not at all)
)";
} // namespace

int learnCommand(const std::vector<std::string>& words, Io io) {
    const Args args = parseArgs(words, {"-o", "--output"});
    if (args.help) {
        io.out << kLearnUsage;
        return kExitOk;
    }
    if (args.positional.size() != 1)
        throw UsageError("expected one SCENARIO file");
    const auto output = args.get("-o") ? args.get("-o") : args.get("--output");
    if (!output)
        throw UsageError("missing option -o FILE");

    const Scenario scenario = loadScenario(args.positional[0]);
    LearningRun run = runLearningSimulation(scenario, {}, progressPrinter(io.err));
    assignTruth(run.map, run.truth_rows, scenario.world);
    saveRobotMap(run.map, *output);
    io.err << "learned " << run.map.lights.size() << " light records over "
           << run.map.trajectory.size() << " trajectory rows; map_id " << run.map.map_id << '\n';
    return kExitOk;
}

} // namespace waymark::cli
