#include "cli_app.hpp"

#include "base/input_error.hpp"
#include "cli_args.hpp"
#include "version_text.hpp"

#include <iostream>
#include <memory>

namespace waymark::cli {
namespace {

constexpr const char* kUsage = R"(usage: waymark-cli COMMAND [ARGS...]

Headless Waymark: every pipeline step, and simulation scenarios judged against ground truth.

commands:
  learn SCENARIO.json -o robot-map.json
        drive the scenario's learning tour in simulation and write the robot map
  correct robot-map.json -o user-map.json [--pairs F] [--pair A:B]
        close the robot map's cycles and write the topologically correct user map
  route convert --robot-map R --user-map U --route route.json -o mission.json [--gap-limit M]
        convert a user-map route into a robot mission, with jumps; warn of long stretches
        without a mapped light
  export --geojson --robot-map R --user-map U [--route F]... -o map.geojson
        the user map and routes as a Nav2 route graph (GeoJSON)
  scenario run SCENARIO.json --report report.json [--out DIR]
        run a whole scenario and write its report (and the maps into DIR)
  scenario sweep SCENARIO.json --noise 0.005,0.01,0.02 --seeds N --report sweep.json
        run a lights scenario over odometry noise x seeds (x light spacing): a table
  markers detect IMAGE...
        read the DataMatrix codes of images, one JSON line per image
  markers sheet --labels A01-A40 --size 0.08 -o codes.pdf [--paper a4|letter]
        a printable PDF of the codes at their exact size, labelled, with cut guides
  markers plan WORLD.json -o PLANNED.world.json [--size 0.08] [--k K] [--max-codes N]
        propose code positions on the walls so every reachable place reads K codes
  markers coverage WORLD.json
        the share of reachable places that read a code of the world's own layout
  robot status --robot HOST:PORT [--tls] [--token-file F]
        reach a running robot as an observer and print its status (and TLS fingerprint)
  robot learn --robot HOST:PORT --scenario S.json -o robot-map.json [--user-map U]
        learn a lights map on a simulated robot by the scenario's tour and write it
  calibrate IMAGE... --board 9x6 --square 0.025 -o camera.yaml
        camera intrinsics from chessboard views, as OpenCV FileStorage YAML

Run 'waymark-cli COMMAND --help' for a command's options, 'waymark-cli --version' for the
version and the git commit it was built from.
Exit status: 0 done, 1 failed at run time, 2 bad input or usage.
)";

} // namespace

ProgressFn progressPrinter(std::ostream& err) {
    auto last = std::make_shared<int>(-1);
    return [&err, last](double fraction, const std::string& what) {
        const int tenth = static_cast<int>(fraction * 10.0 + 1e-9);
        if (tenth == *last)
            return;
        *last = tenth;
        err << "[" << tenth * 10 << "%] " << what << '\n' << std::flush;
    };
}

int runCli(const std::vector<std::string>& words, Io io) {
    if (words.empty()) {
        io.err << kUsage;
        return kExitBadInput;
    }
    const std::string& command = words[0];
    const std::vector<std::string> rest(words.begin() + 1, words.end());
    try {
        if (command == "--help" || command == "-h" || command == "help") {
            io.out << kUsage;
            return kExitOk;
        }
        if (command == "--version") {
            io.out << app::versionText(QStringLiteral("waymark-cli")).toStdString() << '\n';
            return kExitOk;
        }
        if (command == "learn")
            return learnCommand(rest, io);
        if (command == "scenario")
            return scenarioCommand(rest, io);
        if (command == "correct")
            return correctCommand(rest, io);
        if (command == "route")
            return routeCommand(rest, io);
        if (command == "export")
            return exportCommand(rest, io);
        if (command == "markers")
            return markersCommand(rest, io);
        if (command == "calibrate")
            return calibrateCommand(rest, io);
        if (command == "robot")
            return robotCommand(rest, io);
        io.err << "waymark-cli: unknown command '" << command << "'\n" << kUsage;
        return kExitBadInput;
    } catch (const UsageError& e) {
        io.err << "waymark-cli " << command << ": " << e.what() << " (see --help)\n";
        return kExitBadInput;
    } catch (const InputError& e) {
        io.err << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::exception& e) {
        io.err << "waymark-cli " << command << ": error: " << e.what() << '\n';
        return kExitFailed;
    }
}

} // namespace waymark::cli
