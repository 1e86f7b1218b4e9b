// `waymark-cli markers plan` and `markers coverage`: where to stick codes, and how well a
// world's codes cover it (paper Appendix A).
#include "cli_app.hpp"
#include "cli_args.hpp"
#include "code_sheet_pdf.hpp"

#include "base/json_file.hpp"
#include "sim/code_placement_world.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>

namespace waymark::cli {

namespace {
constexpr const char* kPlanUsage =
    R"(usage: waymark-cli markers plan WORLD.json -o PLANNED.world.json [--size M] [--k K]
                                  [--max-codes N] [--sheet CODES.pdf] [--first-letter L]
       waymark-cli markers coverage WORLD.json [--size M] [--k K]

plan proposes where to stick codes on the walls of WORLD so that from every place the robot
reaches (a 0.25 m grid of places a robot of radius 0.25 m reaches from the world's corridor
nodes without touching a wall) at least K codes are readable: nearer than the detector's proven
range (2.5 m for 8 cm codes, proportional to the side), farther than 0.3 m, seen at most 45
degrees from the code's face, with no wall across the line of sight. Candidates lie every
0.25 m along both faces of every wall, 0.15 m from its ends; the planner takes, again and again,
the candidate that brings the most places nearer K codes, then drops codes made redundant.
It writes WORLD with its codes replaced by the plan (labels A01, A02, ...; centre 0.55 m
above the floor) and, with --sheet, the printable sheet of those codes.

coverage reports how well WORLD's own codes cover it, by the same rule.

Both print a JSON summary on stdout: places, covered (places reading K codes or more),
coverage (their share), the codes (label, x, y, yaw), and a line on stderr.

options:
  --size M          side of the printed codes, metres (default 0.08)
  --k K             codes every place should read (default 1; 2 lets neighbouring
                    observation points share codes)
  --max-codes N     place at most N codes (the coverage reached is reported)
  --first-letter L  first label letter of the plan (default A)
  --sheet FILE.pdf  also write the code sheet
  -o FILE           the planned world (written whole or not at all)

Exit status: 0 done, 1 a file could not be written, 2 bad world or options.
)";

int parsePositiveInt(const std::string& option, const std::string& text) {
    try {
        size_t used = 0;
        const int v = std::stoi(text, &used);
        if (used == text.size() && v > 0)
            return v;
    } catch (const std::exception&) {
    }
    throw UsageError(option + " needs a positive whole number, got '" + text + "'");
}

nlohmann::ordered_json summary(const World& world, const PlacementSite& site,
                               const std::vector<int>& counts, int k) {
    int covered = 0;
    for (int n : counts)
        covered += n >= k;
    nlohmann::ordered_json j;
    j["world"] = world.name;
    j["k"] = k;
    j["places"] = site.places.size();
    j["covered"] = covered;
    j["coverage"] = site.places.empty() ? 1.0 : double(covered) / double(site.places.size());
    j["codes"] = nlohmann::ordered_json::array();
    for (const auto& c : world.codes)
        j["codes"].push_back({{"label", c.label}, {"x", c.x}, {"y", c.y}, {"yaw", c.yaw}});
    return j;
}

void sayCoverage(std::ostream& err, const nlohmann::ordered_json& s, const std::string& what) {
    err << what << ": " << std::fixed << std::setprecision(1) << 100.0 * s["coverage"].get<double>()
        << " % of " << s["places"].get<size_t>() << " reachable places read at least "
        << s["k"].get<int>() << (s["k"].get<int>() == 1 ? " code" : " codes") << " ("
        << s["codes"].size() << " codes)\n";
}
} // namespace

int markersPlanCommand(const std::vector<std::string>& words, Io io, bool plan) {
    const Args args = parseArgs(
        words, {"--size", "--k", "--max-codes", "--sheet", "--first-letter", "-o", "--output"});
    if (args.help) {
        io.out << kPlanUsage;
        return kExitOk;
    }
    if (args.positional.size() != 1)
        throw UsageError("give one WORLD.json");
    const double size = args.get("--size")
                            ? parsePositiveLength("--size", *args.get("--size"), " (0.08 for 8 cm)")
                            : 0.08;
    CodePlacementParams params;
    params.visibility = visibilityForCodeSize(size);
    if (const auto k = args.get("--k"))
        params.k = parsePositiveInt("--k", *k);
    const World world = loadWorld(args.positional[0]);
    PlacementSite site;
    try {
        site = placementSiteFor(world);
    } catch (const std::invalid_argument& e) {
        throw UsageError(args.positional[0] + ": " + e.what());
    }
    if (!plan) {
        const auto counts =
            coverageCounts(site.walls, site.places, placedCodesOf(world), params.visibility);
        const auto s = summary(world, site, counts, params.k);
        io.out << s.dump() << '\n';
        sayCoverage(io.err, s, world.name);
        return kExitOk;
    }
    const auto output = args.get("-o") ? args.get("-o") : args.get("--output");
    if (!output || output->empty())
        throw UsageError("missing option -o PLANNED.world.json");
    if (const auto n = args.get("--max-codes"))
        params.max_codes = parsePositiveInt("--max-codes", *n);
    char first = 'A';
    if (const auto l = args.get("--first-letter")) {
        if (l->size() != 1 || *l < "A" || *l > "Z")
            throw UsageError("--first-letter needs one capital letter, got '" + *l + "'");
        first = (*l)[0];
    }
    const CodePlacement placement = planCodePlacement(site.walls, site.places, params);
    if (int(placement.codes.size()) / 99 + first > 'Z')
        throw UsageError("the plan needs more codes than labels A01..Z99 from --first-letter");
    std::vector<std::string> labels;
    for (size_t i = 0; i < placement.codes.size(); ++i)
        labels.push_back(placementLabel(int(i), first));
    const World planned = worldWithPlacedCodes(world, placement.codes, labels, size);
    widgets::CodeSheet sheet;
    const auto sheetPath = args.get("--sheet");
    if (sheetPath) {
        widgets::CodeSheetRequest request;
        for (const auto& c : planned.codes)
            request.labels.push_back(c.label);
        request.side_m = size;
        try {
            sheet = widgets::makeCodeSheet(request);
        } catch (const widgets::CodeSheetError& e) {
            throw UsageError(std::string("--size: ") + e.what());
        }
    }
    writeJsonFileAtomic(*output, worldToOrderedJson(planned));
    if (sheetPath)
        writeCodeSheetPdf(sheet, *sheetPath, "waymark-cli markers plan");
    const auto s = summary(planned, site, placement.counts, params.k);
    io.out << s.dump() << '\n';
    sayCoverage(io.err, s, "planned " + *output);
    return kExitOk;
}

} // namespace waymark::cli
