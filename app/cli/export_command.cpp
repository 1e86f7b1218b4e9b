#include "cli_app.hpp"
#include "cli_args.hpp"

#include "base/json_file.hpp"
#include "route/geojson_export.hpp"

#include <nlohmann/json.hpp>

#include <iostream>

namespace waymark::cli {

namespace {
constexpr const char* kExportUsage =
    R"(usage: waymark-cli export --geojson --robot-map R --user-map U [--route F]... -o map.geojson

Writes the user map and its routes as GeoJSON in the Nav2 route-graph convention (nodes are
Point features with "id", edges MultiLineString features with "id", "startid", "endid"), for
QGIS or a Nav2 route server. Coordinates are user-map metres.
)";
} // namespace

int exportCommand(const std::vector<std::string>& words, Io io) {
    const Args args =
        parseArgs(words, {"--robot-map", "--user-map", "-o", "--route"}, {"--geojson"});
    const std::vector<std::string> routes = args.all("--route"); // repeatable
    if (args.help) {
        io.out << kExportUsage;
        return kExitOk;
    }
    if (!args.get("--geojson"))
        throw UsageError("choose a format: --geojson");
    if (!args.positional.empty())
        throw UsageError("unexpected argument " + args.positional[0]);
    const RobotMap robot = loadRobotMap(args.require("--robot-map"));
    const UserMap user = loadUserMap(args.require("--user-map"));
    std::vector<Route> loaded;
    for (const auto& r : routes)
        loaded.push_back(loadRoute(r));
    const std::string output = args.require("-o");
    nlohmann::ordered_json geo;
    try {
        geo = exportGeoJson(robot, user, loaded);
    } catch (const std::invalid_argument& e) {
        io.err << "waymark-cli export: " << e.what() << '\n';
        return kExitBadInput;
    }
    writeFileAtomic(output, geo.dump(1) + "\n");
    io.err << "wrote " << user.lights.size() << " nodes and " << loaded.size() << " routes to "
           << output << '\n';
    return kExitOk;
}

} // namespace waymark::cli
