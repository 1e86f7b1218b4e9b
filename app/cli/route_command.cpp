#include "cli_app.hpp"
#include "cli_args.hpp"

#include "base/json_file.hpp"
#include "route/route_conversion.hpp"

#include <iostream>

namespace waymark::cli {

namespace {
constexpr const char* kRouteUsage =
    R"(usage: waymark-cli route convert --robot-map R --user-map U --route route.json -o mission.json

Converts a route drawn on the user map into a mission in robot-map coordinates (paper §4.2),
with a jump wherever the route passes between two records of one light.
  --robot-map FILE   the robot map the user map was made from
  --user-map FILE    the user map the route was drawn on
  --route FILE       the route (format waymark-route)
  -o FILE            where to write the mission (written whole or not at all)
)";
} // namespace

int routeCommand(const std::vector<std::string>& words, Io io) {
    const Args args = parseArgs(words, {"--robot-map", "--user-map", "--route", "-o"});
    if (args.help) {
        io.out << kRouteUsage;
        return kExitOk;
    }
    if (args.positional.size() != 1 || args.positional[0] != "convert")
        throw UsageError("expected 'route convert'");
    const RobotMap robot = loadRobotMap(args.require("--robot-map"));
    const UserMap user = loadUserMap(args.require("--user-map"));
    const std::string routePath = args.require("--route");
    const Route route = loadRoute(routePath);
    const std::string output = args.require("-o");
    Mission mission;
    try {
        mission = convertRoute(route, robot, user);
    } catch (const RouteError& e) {
        io.err << routePath << ": " << e.what() << '\n';
        return kExitBadInput;
    }
    writeJsonFileAtomic(output, missionToJson(mission));
    const auto [segments, jumps] = mission.counts();
    io.err << "mission \"" << mission.name << "\": " << segments << " segments, " << jumps
           << " jumps, " << mission.length() << " m\n";
    return kExitOk;
}

} // namespace waymark::cli
