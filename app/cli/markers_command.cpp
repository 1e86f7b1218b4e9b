#include "cli_app.hpp"
#include "cli_args.hpp"

#include "markers/code_detector.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <iostream>

namespace waymark::cli {

namespace {
constexpr const char* kMarkersUsage =
    R"(usage: waymark-cli markers detect IMAGE... [--max-candidates N] [--no-fallback]
       waymark-cli markers sheet --labels LIST -o FILE.pdf [--size M] [--paper a4|letter]
                                 (see 'waymark-cli markers sheet --help')
       waymark-cli markers plan WORLD.json -o PLANNED.world.json [--size M] [--max-codes N]
       waymark-cli markers coverage WORLD.json    (see 'waymark-cli markers plan --help')
       waymark-cli markers free-floor MAP.json    (see 'waymark-cli markers free-floor --help')

Reads the DataMatrix codes of each image and prints one JSON line per image, in order:
  {"image": PATH, "codes": [{"label": TEXT, "corners": [[x, y], x4]}], "ms": TIME}
Corners are pixels (pixel centres at integers), starting at the corner where the two solid
finder bars meet, then the end of the solid bottom bar, the opposite corner and the end of the
solid left bar. Labels are the code's bytes read as ISO 8859-1 (DataMatrix's default), written
as UTF-8; a code with an ECI (a character set named in the symbol) is converted from that set
and its line has "eci": N. "ms" is the detection time, without reading the file.

options:
  --max-candidates N  candidate regions of one image handed to libdmtx, best first
                      (default 12); every limit counts work, never time, so an image
                      reads the same however busy the machine
  --no-fallback       skip the whole-image passes made when no candidate region decodes

Every image is processed. An image that cannot be read prints a message on stderr and no line;
the exit status is then 2 once all images are done.
)";

// DataMatrix data is ISO 8859-1 unless an ECI says otherwise; JSON needs UTF-8.
std::string latin1ToUtf8(const std::string& bytes) {
    std::string out;
    out.reserve(bytes.size());
    for (const unsigned char c : bytes) {
        if (c < 0x80) {
            out.push_back(char(c));
        } else {
            out.push_back(char(0xC0 | (c >> 6)));
            out.push_back(char(0x80 | (c & 0x3F)));
        }
    }
    return out;
}

double round2(double v) {
    return std::round(v * 100.0) / 100.0;
}

int detectSubcommand(const std::vector<std::string>& words, Io io) {
    const Args args = parseArgs(words, {"--max-candidates", "--budget"}, {"--no-fallback"});
    if (args.help) {
        io.out << kMarkersUsage;
        return kExitOk;
    }
    if (args.get("--budget"))
        throw UsageError("--budget (milliseconds) is gone: detection limits count work, not "
                         "time; use --max-candidates N");
    if (args.positional.empty())
        throw UsageError("give at least one IMAGE");
    CodeDetectorParams params;
    if (const auto n = args.get("--max-candidates")) {
        try {
            size_t used = 0;
            params.max_candidates = std::stoi(*n, &used);
            if (used != n->size() || params.max_candidates < 1)
                throw std::exception();
        } catch (const std::exception&) {
            throw UsageError("--max-candidates needs a positive whole number, got '" + *n + "'");
        }
    }
    params.whole_image_fallback = !args.get("--no-fallback");

    int status = kExitOk;
    for (const std::string& path : args.positional) {
        const cv::Mat gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
        if (gray.empty()) {
            io.err << path << ": cannot read image (missing, unreadable or not an image)\n";
            status = kExitBadInput;
            continue;
        }
        const CodeDetectionResult r = detectCodes(gray, params);
        nlohmann::ordered_json line;
        line["image"] = path;
        line["codes"] = nlohmann::ordered_json::array();
        for (const auto& code : r.codes) {
            nlohmann::ordered_json c;
            // With an ECI the detector already gave UTF-8; without, ISO 8859-1 bytes.
            c["label"] = code.eci >= 0 ? code.label : latin1ToUtf8(code.label);
            if (code.eci >= 0)
                c["eci"] = code.eci;
            c["corners"] = nlohmann::ordered_json::array();
            for (const auto& p : code.corners)
                c["corners"].push_back({round2(p.x()), round2(p.y())});
            line["codes"].push_back(std::move(c));
        }
        line["ms"] = round2(r.ms);
        io.out << line.dump() << '\n' << std::flush;
    }
    return status;
}
} // namespace

int markersCommand(const std::vector<std::string>& words, Io io) {
    if (words.empty() || words[0] == "--help" || words[0] == "-h") {
        (words.empty() ? io.err : io.out) << kMarkersUsage;
        return words.empty() ? kExitBadInput : kExitOk;
    }
    if (words[0] == "detect")
        return detectSubcommand({words.begin() + 1, words.end()}, io);
    if (words[0] == "sheet")
        return markersSheetCommand({words.begin() + 1, words.end()}, io);
    if (words[0] == "free-floor")
        return markersFreeFloorCommand({words.begin() + 1, words.end()}, io);
    if (words[0] == "plan" || words[0] == "coverage")
        return markersPlanCommand({words.begin() + 1, words.end()}, io, words[0] == "plan");
    throw UsageError("unknown markers subcommand '" + words[0] + "'");
}

} // namespace waymark::cli
