#include "cli_app.hpp"
#include "cli_args.hpp"

#include "base/json_file.hpp"
#include "route/route_conversion.hpp"
#include "route/route_health.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace waymark::cli {

namespace {
constexpr const char* kRouteUsage =
    R"(usage: waymark-cli route convert --robot-map R --user-map U --route route.json -o mission.json [--gap-limit M]

Converts a route drawn on the user map into a mission in robot-map coordinates (paper §4.2),
with a jump wherever the route passes between two records of one light.
  --robot-map FILE   the robot map the user map was made from
  --user-map FILE    the user map the route was drawn on
  --route FILE       the route (format waymark-route)
  -o FILE            where to write the mission (written whole or not at all)
  --gap-limit M      metres a segment may run without a mapped light within 1 m of it before
                     a warning (default 10: the paper's robot needed lights "typically less
                     than 10 m" apart, §6)

The mission's "report" holds, per segment, the lights passed and the longest stretch without
one. Each segment over the limit gets a line on stderr (the exit status stays 0):
  warning: segment 3 (step 5): 14.2 m without a mapped light (limit 10.0 m), 1 light passed
(segment: 0-based among the segments; step: 0-based index in the mission's "steps").
)";

// One line per segment over the limit, in driving order.
void printWarnings(const RouteHealth& health, std::ostream& err) {
    for (const auto& s : health.segments) {
        if (!s.warning)
            continue;
        char line[200];
        std::snprintf(line, sizeof line,
                      "warning: segment %zu (step %zu): %.1f m without a mapped light (limit "
                      "%.1f m), %d light%s passed\n",
                      s.segment, s.step, s.longest_gap, health.gap_limit, s.lights_passed,
                      s.lights_passed == 1 ? "" : "s");
        err << line;
    }
}
} // namespace

int routeCommand(const std::vector<std::string>& words, Io io) {
    const Args args =
        parseArgs(words, {"--robot-map", "--user-map", "--route", "-o", "--gap-limit"});
    if (args.help) {
        io.out << kRouteUsage;
        return kExitOk;
    }
    if (args.positional.size() != 1 || args.positional[0] != "convert")
        throw UsageError("expected 'route convert'");
    RouteHealthParams healthParams;
    if (const auto g = args.get("--gap-limit"))
        healthParams.gap_limit = parsePositiveLength("--gap-limit", *g);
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
    const RouteHealth health = checkRouteHealth(mission, robot, healthParams);
    nlohmann::ordered_json doc = missionToJson(mission);
    doc["report"] = routeHealthToJson(health);
    writeJsonFileAtomic(output, doc);
    const auto [segments, jumps] = mission.counts();
    io.err << "mission \"" << mission.name << "\": " << segments << " segments, " << jumps
           << " jumps, " << mission.length() << " m\n";
    printWarnings(health, io.err);
    return kExitOk;
}

} // namespace waymark::cli
