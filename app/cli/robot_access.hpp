#pragma once

#include "cli_app.hpp"
#include "cli_args.hpp"
#include "robot_client.hpp"

#include <optional>
#include <string>
#include <vector>

namespace waymark::cli {

// The options of a command that reaches a robot over TCP, next to --robot.
inline const std::vector<std::string> kRobotValueOptions = {"--fingerprint", "--known-robots",
                                                            "--token-file"};
inline const std::vector<std::string> kRobotFlagOptions = {"--tls", "--accept-new"};

// Their usage text, for a command's help.
inline constexpr const char* kRobotUsage =
    R"(  --token-file F  the robot's token (beyond loopback a robot requires one)
  --tls           connect with TLS; the robot's certificate is checked against the list of
                  known robots (~/.config/waymark/known_robots, or --known-robots F)
  --accept-new    trust a robot the list does not hold yet and add it (else asked on a
                  terminal, refused in a script)
  --fingerprint X trust exactly the certificate with SHA-256 X (implies --tls)
)";

// How to reach the robot: where, with TLS or not, with which token.
struct RobotAccess {
    std::string address;
    TlsOptions tls;
    std::optional<std::string> token;
};

// Reads --tls, --fingerprint, --accept-new, --known-robots and --token-file. A robot the list
// does not hold is trusted with --accept-new, else asked about on a terminal (io.err and stdin).
// Throws UsageError on a bad combination and std::runtime_error on an unreadable token file.
RobotAccess robotAccess(const Args& args, const std::string& address, Io io);

} // namespace waymark::cli
