// `waymark-cli robot status --robot HOST:PORT [--tls ...]`: reach a robot, say hello as an
// observer and print its status; the way to check a robot and trust its certificate once.
#include "cli_app.hpp"
#include "cli_args.hpp"
#include "robot_access.hpp"
#include "robot_client.hpp"

#include <string>

namespace waymark::cli {

namespace {
constexpr const char* kRobotCommandUsage =
    R"(usage: waymark-cli robot status --robot HOST:PORT [--tls] [--token-file F]
                  [--accept-new] [--fingerprint X] [--known-robots F]

Connects to a running waymarkd as an observer (nothing on the robot changes) and prints its
hello and status replies as JSON: the robot's name, whether it is simulated, its state, pose and
map. With --tls it prints the certificate's fingerprint too.
  --robot H:P     the robot's address
%ROBOT%Exit status: 0 reached, 1 not reached or refused (the reason on stderr), 2 bad usage.
)";
} // namespace

int robotCommand(const std::vector<std::string>& words, Io io) {
    std::vector<std::string> valueOptions = {"--robot"};
    valueOptions.insert(valueOptions.end(), kRobotValueOptions.begin(), kRobotValueOptions.end());
    const Args args = parseArgs(words, valueOptions, kRobotFlagOptions);
    if (args.help) {
        std::string usage = kRobotCommandUsage;
        usage.replace(usage.find("%ROBOT%"), 7, kRobotUsage);
        io.out << usage;
        return kExitOk;
    }
    if (args.positional.size() != 1 || args.positional[0] != "status")
        throw UsageError(args.positional.empty()
                             ? "expected 'status'"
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
