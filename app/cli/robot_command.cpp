// `waymark-cli robot status --robot HOST:PORT [--tls ...]`: reach a robot, say hello as an
// observer and print its status; the way to check a robot and trust its certificate once.
// `waymark-cli robot learn --robot HOST:PORT --scenario S -o robot-map.json`: learn a lights map
// on a simulated robot by its scenario's tour (the fleet simulation's set-up).
#include "cli_app.hpp"
#include "cli_args.hpp"
#include "remote_scenario.hpp"
#include "robot_access.hpp"
#include "robot_client.hpp"

#include "lights/loop_closing.hpp"
#include "lights/robot_map.hpp"
#include "lights/user_map.hpp"
#include "sim/scenario.hpp"

#include <string>

namespace waymark::cli {

namespace {
constexpr const char* kRobotCommandUsage =
    R"(usage: waymark-cli robot status --robot HOST:PORT [--tls] [--token-file F]
                  [--accept-new] [--fingerprint X] [--known-robots F]
       waymark-cli robot learn --robot HOST:PORT --scenario S.json -o robot-map.json
                  [--user-map user-map.json] [robot options]

status: connects to a running waymarkd as an observer (nothing on the robot changes) and prints
its hello and status replies as JSON: the robot's name, whether it is simulated, its state, pose
and map. With --tls it prints the certificate's fingerprint too.
learn: as the controller of a simulated robot, learns a lights map by the scenario's learning
tour (learn.start, learn.tour, learn.stop), writes the map the robot now holds and, with
--user-map, the user map closed at its labelled crossings (as `correct` does).
  --robot H:P     the robot's address
%ROBOT%Exit status: 0 reached, 1 not reached or refused (the reason on stderr), 2 bad usage.
)";

int learnOnRobot(const Args& args, Io io) {
    const Scenario scenario = loadScenario(args.require("--scenario"));
    const std::string out = args.require("-o");
    if (scenario.modality != "lights")
        throw UsageError("robot learn: the scenario's modality is " + scenario.modality +
                         ", only lights maps are learnt this way");
    const RobotAccess access = robotAccess(args, args.require("--robot"), io);
    RobotClient client(access.address, access.tls);
    namespace p = protocol;
    client.request(p::Hello{p::kProtocolVersion, "waymark-cli", p::Role::Controller, access.token});
    const RobotMap map = learnLightsOnRobot(client, scenario.learn.tour);
    saveRobotMap(map, out);
    io.err << "robot map " << map.map_id.substr(0, 12) << ": " << map.lights.size()
           << " light records -> " << out << '\n';
    if (const auto user = args.get("--user-map")) {
        saveUserMap(closeLoops(map, cyclesFromCrossings(map)), *user);
        io.err << "user map -> " << *user << '\n';
    }
    return kExitOk;
}
} // namespace

int robotCommand(const std::vector<std::string>& words, Io io) {
    std::vector<std::string> valueOptions = {"--robot", "--scenario", "-o", "--user-map"};
    valueOptions.insert(valueOptions.end(), kRobotValueOptions.begin(), kRobotValueOptions.end());
    const Args args = parseArgs(words, valueOptions, kRobotFlagOptions);
    if (args.help) {
        std::string usage = kRobotCommandUsage;
        usage.replace(usage.find("%ROBOT%"), 7, kRobotUsage);
        io.out << usage;
        return kExitOk;
    }
    if (args.positional.size() == 1 && args.positional[0] == "learn")
        return learnOnRobot(args, io);
    if (args.positional.size() != 1 || args.positional[0] != "status")
        throw UsageError(args.positional.empty()
                             ? "expected 'status' or 'learn'"
                             : "unknown sub-command '" + args.positional[0] + "'");
    const RobotAccess access = robotAccess(args, args.require("--robot"), io);
    RobotClient client(access.address, access.tls);
    namespace p = protocol;
    const p::Reply hello = client.request(
        p::Hello{p::kProtocolVersion, "waymark-cli", p::Role::Observer, access.token});
    const p::Reply status = client.request(p::StatusRequest{});
    nlohmann::ordered_json out;
    out["robot"] = access.address;
    out["tls"] = access.tls.enabled;
    if (access.tls.enabled)
        out["certificate_sha256"] = client.peerFingerprint();
    out["hello"] = hello.fields;
    out["status"] = status.fields;
    io.out << out.dump(2) << '\n';
    return kExitOk;
}

} // namespace waymark::cli
