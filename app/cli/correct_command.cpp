#include "cli_app.hpp"
#include "cli_args.hpp"

#include "base/json_fields.hpp"
#include "base/json_file.hpp"
#include "lights/user_map_builder.hpp"

#include <chrono>
#include <iostream>

namespace waymark::cli {

namespace {
constexpr const char* kCorrectUsage =
    R"(usage: waymark-cli correct robot-map.json -o user-map.json [--pairs pairs.json] [--no-crossings]

Closes the robot map's open cycles (paper §4.1.2) and writes the user map.
Cycles come from the crossing labels given while learning (each revisit of a label closes the
cycle from its previous record) and from explicit pairs of robot-map lights.
  -o FILE          where to write the user map (written whole or not at all)
  --pairs FILE     JSON object {"pairs": [["l12", "l40"], ...]}: records of one light
  --pair A:B       one such pair (repeatable: --pair A:B --pair C:D, or A:B,C:D)
  --no-crossings   ignore crossing labels
  --method M       least-squares (default: eq. 1-2 closes and merges, then least squares over
                   every loop constraint re-estimates the geometry) or eq1-2 (the paper alone)
)";

// Reads a JSON array of [first, second] robot-map light pairs. Throws InputError.
std::vector<CyclePair> loadPairs(const std::string& path) {
    const nlohmann::ordered_json doc = readOrderedJsonFile(path);
    const JsonCursor root(doc, path);
    std::vector<CyclePair> out;
    for (const auto& item : root.requireArray("pairs").items()) {
        item.expectArray();
        if (item.size() != 2)
            item.fail("expected [first, second]");
        out.push_back({item.at(0).string(), item.at(1).string()});
    }
    return out;
}
} // namespace

int correctCommand(const std::vector<std::string>& words, Io io) {
    const Args args = parseArgs(words, {"-o", "--pairs", "--pair", "--method"}, {"--no-crossings"});
    if (args.help) {
        io.out << kCorrectUsage;
        return kExitOk;
    }
    if (args.positional.size() != 1)
        throw UsageError("expected one robot-map file");
    const std::string output = args.require("-o");
    UserMapMethod method = kDefaultUserMapMethod;
    if (const auto m = args.get("--method")) {
        const auto named = userMapMethodFromString(*m);
        if (!named)
            throw UsageError("--method expects least-squares or eq1-2, got " + *m);
        method = *named;
    }
    const RobotMap robot = loadRobotMap(args.positional[0]);
    std::vector<CyclePair> pairs;
    if (!args.get("--no-crossings"))
        pairs = cyclesFromCrossings(robot);
    if (const auto f = args.get("--pairs")) {
        const auto more = loadPairs(*f);
        pairs.insert(pairs.end(), more.begin(), more.end());
    }
    for (const std::string& p : args.all("--pair")) { // repeatable, each also A:B,C:D
        std::string rest = p;
        while (!rest.empty()) {
            const auto comma = rest.find(',');
            const std::string one = rest.substr(0, comma);
            rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
            const auto colon = one.find(':');
            if (colon == std::string::npos)
                throw UsageError("--pair expects FIRST:SECOND, got " + one);
            pairs.push_back({one.substr(0, colon), one.substr(colon + 1)});
        }
    }
    const auto t0 = std::chrono::steady_clock::now();
    UserMap user;
    try {
        user = buildUserMap(robot, pairs, method);
    } catch (const std::invalid_argument& e) {
        io.err << "waymark-cli correct: " << args.positional[0] << ": " << e.what() << '\n';
        return kExitBadInput;
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    saveUserMap(user, output);
    io.err << "closed " << user.cycles.size() << " cycles (" << toString(user.method) << ") in "
           << ms << " ms: " << robot.lights.size() << " records -> " << user.lights.size()
           << " user lights\n";
    return kExitOk;
}

} // namespace waymark::cli
