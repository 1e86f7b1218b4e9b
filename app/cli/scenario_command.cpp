#include "cli_app.hpp"
#include "cli_args.hpp"

#include "base/json_file.hpp"
#include "eval/markers_scenario_runner.hpp"
#include "eval/scenario_runner.hpp"
#include "eval/scenario_sweep.hpp"
#include "eval/topo_scenario_runner.hpp"
#include "eval/topo_sweep.hpp"
#include "markers/marker_map_io.hpp"
#include "remote_scenario.hpp"
#include "robot_access.hpp"
#include "robot_client.hpp"
#include "sim/scenario.hpp"
#include "topo/topo_map_io.hpp"

#include <cmath>
#include <sstream>
#include <thread>

#include <filesystem>
#include <iostream>

namespace waymark::cli {

namespace {
constexpr const char* kScenarioUsage =
    R"(usage: waymark-cli scenario run SCENARIO.json --report report.json [--out DIR]
       waymark-cli scenario sweep SCENARIO.json --noise 0.005,0.01,0.02 [--seeds N]
                   [--spacing S,...] [--lights-off F] [--jobs J] --report sweep.json

Runs a whole scenario in simulation and measures it against ground truth.
  --report FILE   the report (JSON, DESIGN.md §3), written whole or not at all
  --robot H:P     drive a running `waymarkd --sim` over TCP instead of the in-process
                  simulation (figures that need ground truth the robot keeps are null)
  --out DIR       also write robot-map.json, user-map.json, route-N.json and mission-N.json
                  into DIR (created if missing); markers scenarios write marker-map.json
With --robot:
%ROBOT%A markers scenario (modality "markers") learns its observation points, runs every task
for every robot wear and prints a Table-I-like summary on stderr. A topological scenario
(modality "topo") explores, localises from each kidnapped start and runs every task; --out
writes topo-map.json.

sweep runs a lights scenario over a grid (is my robot's odometry good enough for this
building?) and prints one table line per cell: routes reached, worst and median arrival
error, median user-map rms, duplicate lights left, false merges, wrong corrections.
  --noise LIST    odometry noise values (default: the scenario's)
  --seeds N       runs per cell, seeds scenario seed .. seed+N-1 (default 3)
  --spacing LIST  light spacings, m (worlds with automatic lights only)
  --lights-off F  switch off this share of the lights while driving (0..1)
  --jobs J        runs in parallel (default: the number of processors)
  --report FILE   the sweep report (JSON, docs/formats.md), written whole or not at all
A topological scenario's sweep runs noise x seeds x rules and prints per cell the runs that
met every truth check, junctions classified, doors taken for outlets, maps as built, false
loop closures, kidnapped starts localised, tasks reached and the worst arrival error.
  --rules LIST    fused (lengths and turns in P(o|s), default), paper (corridor types alone)
Progress goes to stderr.
)";

// Parses "a,b,c" into numbers; `option` names the option in messages.
std::vector<double> numberList(const std::string& text, const std::string& option) {
    std::vector<double> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        size_t used = 0;
        double v = 0;
        try {
            v = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != item.size() || !(v >= 0) || !std::isfinite(v))
            throw UsageError(option + ": \"" + item + "\" is not a non-negative number");
        out.push_back(v);
    }
    if (out.empty())
        throw UsageError(option + ": expected a comma-separated list of numbers");
    return out;
}

// Reads --seeds: runs per cell, a whole number from 1 to 1000.
int seedCount(const std::string& text) {
    const auto v = numberList(text, "--seeds");
    if (v.size() != 1 || v[0] < 1 || v[0] != std::floor(v[0]) || v[0] > 1000)
        throw UsageError("--seeds: expected a whole number from 1 to 1000, got " + text);
    return static_cast<int>(v[0]);
}

// A topological scenario's sweep: noise x seeds x rules.
int topoSweepCommand(const Args& args, const Scenario& scenario, const std::string& reportPath,
                     Io io) {
    for (const char* o : {"--spacing", "--lights-off"})
        if (args.get(o))
            throw UsageError(std::string(o) + " is an option of lights sweeps");
    TopoSweepGrid grid;
    if (const auto n = args.get("--noise"))
        grid.noise = numberList(*n, "--noise");
    if (const auto s = args.get("--seeds"))
        grid.seeds = seedCount(*s);
    if (const auto r = args.get("--rules")) {
        grid.rules.clear();
        std::stringstream in(*r);
        for (std::string item; std::getline(in, item, ',');) {
            if (item != "fused" && item != "paper")
                throw UsageError("--rules: \"" + item + "\" is no rule (expected fused, paper)");
            grid.rules.push_back(item);
        }
    }
    const auto report =
        runTopoSweep(scenario, grid, [&](const std::string& m) { io.err << m << '\n'; });
    writeJsonFileAtomic(reportPath, report);
    io.out << topoSweepTable(report);
    return kExitOk;
}

int sweepCommand(const Args& args, Io io) {
    if (args.positional.size() != 2)
        throw UsageError("expected one SCENARIO file");
    const std::string reportPath = args.require("--report");
    if (const Scenario topo = loadScenario(args.positional[1]); topo.topo)
        return topoSweepCommand(args, topo, reportPath, io);
    if (args.get("--rules"))
        throw UsageError("--rules is an option of topological sweeps");
    SweepGrid grid;
    if (const auto n = args.get("--noise"))
        grid.noise = numberList(*n, "--noise");
    if (const auto s = args.get("--spacing")) {
        grid.spacing = numberList(*s, "--spacing");
        for (double v : grid.spacing)
            if (v < 1.0)
                throw UsageError("--spacing: " + std::to_string(v) + " m is under 1 m");
    }
    if (const auto s = args.get("--seeds"))
        grid.seeds = seedCount(*s);
    if (const auto f = args.get("--lights-off")) {
        const auto v = numberList(*f, "--lights-off");
        if (v.size() != 1 || v[0] > 1)
            throw UsageError("--lights-off: expected one share from 0 to 1, got " + *f);
        grid.lights_off_fraction = v[0];
    }
    grid.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (const auto j = args.get("--jobs")) {
        const auto v = numberList(*j, "--jobs");
        if (v.size() != 1 || v[0] < 1 || v[0] != std::floor(v[0]) || v[0] > 64)
            throw UsageError("--jobs: expected a whole number from 1 to 64, got " + *j);
        grid.jobs = static_cast<int>(v[0]);
    }
    const Scenario scenario = loadScenario(args.positional[1]);
    if (scenario.markers || scenario.modality != "lights")
        throw UsageError("sweep runs lights scenarios only");
    std::vector<SweepCell> cells;
    try {
        cells = runSweep(scenario, grid, [&](double, const std::string& what) {
            io.err << what << '\n' << std::flush;
        });
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    writeJsonFileAtomic(reportPath, sweepToJson(scenario.name, grid, cells));
    io.out << sweepTable(cells);
    for (double s :
         grid.spacing.empty() ? std::vector<double>{cells.front().spacing} : grid.spacing) {
        const auto cliff = sweepCliff(cells, s);
        io.out << "spacing " << s << " m: "
               << (cliff ? "routes reached drop below 95 % at noise " + std::to_string(*cliff)
                         : std::string("routes reached stay at or above 95 % over this grid"))
               << '\n';
    }
    return kExitOk;
}
} // namespace

int scenarioCommand(const std::vector<std::string>& words, Io io) {
    std::vector<std::string> valueOptions = {"--report",     "--out",   "--robot",
                                             "--noise",      "--seeds", "--spacing",
                                             "--lights-off", "--jobs",  "--rules"};
    valueOptions.insert(valueOptions.end(), kRobotValueOptions.begin(), kRobotValueOptions.end());
    const Args args = parseArgs(words, valueOptions, kRobotFlagOptions);
    if (args.help || args.positional.empty()) {
        if (!args.help)
            throw UsageError("expected 'run'");
        std::string usage = kScenarioUsage;
        usage.replace(usage.find("%ROBOT%"), 7, kRobotUsage);
        io.out << usage;
        return kExitOk;
    }
    if (args.positional[0] == "sweep")
        return sweepCommand(args, io);
    if (args.positional[0] != "run")
        throw UsageError("unknown sub-command '" + args.positional[0] + "'");
    for (const char* o : {"--noise", "--seeds", "--spacing", "--lights-off", "--jobs", "--rules"})
        if (args.get(o))
            throw UsageError(std::string(o) + " is an option of 'scenario sweep'");
    if (args.positional.size() != 2)
        throw UsageError("expected one SCENARIO file");
    const std::string reportPath = args.require("--report");

    const Scenario scenario = loadScenario(args.positional[1]);
    if (scenario.topo) {
        if (args.get("--robot"))
            throw UsageError("--robot drives the lights modality only");
        const TopoRunOutput run =
            runTopoScenario(scenario, [&](const std::string& m) { io.err << m << '\n'; });
        if (const auto dir = args.get("--out")) {
            std::filesystem::create_directories(*dir);
            writeJsonFileAtomic((std::filesystem::path(*dir) / "topo-map.json").string(),
                                topoMapToJson(run.map, run.map_id));
        }
        writeJsonFileAtomic(reportPath, run.report);
        io.out << run.report.dump(2) << '\n';
        return kExitOk;
    }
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
    if (!args.get("--robot"))
        for (const auto& o : {kRobotValueOptions, kRobotFlagOptions})
            for (const std::string& name : o)
                if (args.options.count(name))
                    throw UsageError(name + " needs --robot");
    ScenarioOutcome outcome;
    if (const auto robot = args.get("--robot")) {
        const RobotAccess access = robotAccess(args, *robot, io);
        RobotClient client(access.address, access.tls);
        outcome = runScenarioOnRobot(scenario, client, progressPrinter(io.err), access.token);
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
