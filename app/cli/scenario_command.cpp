#include "cli_app.hpp"
#include "cli_args.hpp"

#include "io/json_file.hpp"
#include "io/scenario.hpp"
#include "markers/marker_map_io.hpp"
#include "remote_scenario.hpp"
#include "robot_client.hpp"
#include "sim/markers_scenario_runner.hpp"
#include "sim/scenario_runner.hpp"

#include <filesystem>
#include <iostream>

namespace waymark::cli {

namespace {
constexpr const char* kScenarioUsage =
    R"(usage: waymark-cli scenario run SCENARIO.json --report report.json [--out DIR]

Runs a whole scenario in simulation and measures it against ground truth.
  --report FILE   the report (JSON, DESIGN.md §3), written whole or not at all
  --robot H:P     drive a running `waymarkd --sim` over TCP instead of the in-process
                  simulation (figures that need ground truth the robot keeps are null)
  --out DIR       also write robot-map.json, user-map.json, route-N.json and mission-N.json
                  into DIR (created if missing); markers scenarios write marker-map.json
A markers scenario (modality "markers") learns its observation points, runs every task
for every robot wear and prints a Table-I-like summary on stderr.
)";
} // namespace

int scenarioCommand(const std::vector<std::string>& words, Io io) {
    const Args args = parseArgs(words, {"--report", "--out", "--robot"});
    if (args.help || args.positional.empty()) {
        if (!args.help)
            throw UsageError("expected 'run'");
        io.out << kScenarioUsage;
        return kExitOk;
    }
    if (args.positional[0] != "run")
        throw UsageError("unknown sub-command '" + args.positional[0] + "'");
    if (args.positional.size() != 2)
        throw UsageError("expected one SCENARIO file");
    const std::string reportPath = args.require("--report");

    const Scenario scenario = loadScenario(args.positional[1]);
    if (scenario.markers) {
        if (args.get("--robot"))
            throw UsageError("--robot drives the lights modality only");
        const MarkersRunOutput run =
            runMarkersScenario(scenario, [&](const std::string& m) { io.err << m << '\n'; });
        if (const auto dir = args.get("--out")) {
            std::filesystem::create_directories(*dir);
            saveMarkerMap(run.map, (std::filesystem::path(*dir) / "marker-map.json").string());
        }
        writeJsonFileAtomic(reportPath, run.report);
        io.out << run.report.dump(2) << '\n';
        io.err << markersSummary(run.report);
        return kExitOk;
    }
    ScenarioOutcome outcome;
    if (const auto robot = args.get("--robot")) {
        RobotClient client(*robot);
        outcome = runScenarioOnRobot(scenario, client, progressPrinter(io.err));
    } else {
        outcome = runScenario(scenario, {}, progressPrinter(io.err));
    }
    if (const auto dir = args.get("--out")) {
        std::filesystem::create_directories(*dir);
        const std::filesystem::path d(*dir);
        saveRobotMap(outcome.learning.map, (d / "robot-map.json").string());
        saveUserMap(outcome.user_map, (d / "user-map.json").string());
        for (size_t i = 0; i < outcome.routes.size(); ++i) {
            const std::string stem = "route-" + std::to_string(i + 1);
            writeJsonFileAtomic((d / (stem + ".json")).string(),
                                routeToJson(outcome.routes[i].route));
            writeJsonFileAtomic((d / ("mission-" + std::to_string(i + 1) + ".json")).string(),
                                missionToJson(outcome.routes[i].mission));
        }
    }
    writeJsonFileAtomic(reportPath, outcome.report);
    io.out << outcome.report.dump(2) << '\n';
    return kExitOk;
}

} // namespace waymark::cli
