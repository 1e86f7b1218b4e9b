// `waymark-cli markers free-floor`: the floor a marker map's images show to be open, as the
// navigator plans over it (free_space.hpp).
#include "cli_app.hpp"
#include "cli_args.hpp"

#include "base/json_file.hpp"
#include "markers/free_space.hpp"
#include "markers/marker_map_io.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace waymark::cli {

namespace {
constexpr const char* kFreeFloorUsage =
    R"(usage: waymark-cli markers free-floor MARKER-MAP.json [--global-map ID] [--image FILE.png]

Prints, for one global map of MARKER-MAP (default: the first), the floor its images show to be
open: the robot's footprint at each observation point (0.3 m); two codes read from one point
on one wall clear the triangle between them and the point; two points within 3 m that read
common codes on both sides of the line between them clear the triangles from that line to those
codes. The navigator plans over that floor (a walk keeps 0.25 m from anything not known open).
Prints a JSON summary (cell size, free area in square metres, the largest clearance) on stdout;
with --image, also writes the clearance as a grey image (white: 1 m or more; black: not known
free; up is +y), observation points in blue and codes in red.

Exit status: 0 done, 1 the image could not be written, 2 bad map or options.
)";
} // namespace

int markersFreeFloorCommand(const std::vector<std::string>& words, Io io) {
    const Args args = parseArgs(words, {"--global-map", "--image"});
    if (args.help) {
        io.out << kFreeFloorUsage;
        return kExitOk;
    }
    if (args.positional.size() != 1)
        throw UsageError("give one MARKER-MAP.json");
    const MarkerMap map = loadMarkerMap(args.positional[0]);
    if (map.global_maps.empty())
        throw UsageError(args.positional[0] + ": the map has no global map");
    const GlobalMap* g = &map.global_maps.front();
    if (const auto id = args.get("--global-map")) {
        g = nullptr;
        for (const GlobalMap& x : map.global_maps)
            if (std::to_string(x.id) == *id)
                g = &x;
        if (!g)
            throw UsageError(args.positional[0] + ": no global map " + *id);
    }
    const FreeSpace f = freeSpaceOf(map, *g);
    if (f.clearance.empty())
        throw UsageError(args.positional[0] + ": global map " + std::to_string(g->id) +
                         " has no observation point with its local map");
    double maxClear = 0;
    cv::minMaxLoc(f.clearance, nullptr, &maxClear);
    const double area = cv::countNonZero(f.clearance > 0) * f.cell_m * f.cell_m;
    nlohmann::ordered_json out{{"global_map", g->id},
                               {"cell_m", f.cell_m},
                               {"free_area_m2", std::round(area * 100) / 100},
                               {"max_clearance_m", std::round(maxClear * 1000) / 1000}};
    io.out << out.dump() << '\n';
    if (const auto image = args.get("--image")) {
        cv::Mat grey;
        f.clearance.convertTo(grey, CV_8U, 255.0);
        cv::Mat bgr;
        cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
        const auto px = [&](const Eigen::Vector2d& q) {
            return cv::Point(int((q.x() - f.origin.x()) / f.cell_m),
                             int((q.y() - f.origin.y()) / f.cell_m));
        };
        for (const auto& [name, p] : g->observation_points)
            cv::circle(bgr, px(p.t), 3, {255, 0, 0}, cv::FILLED);
        for (const auto& [label, c] : g->codes)
            cv::circle(bgr, px(c.pose.t), 2, {0, 0, 255}, cv::FILLED);
        cv::flip(bgr, bgr, 0);
        std::vector<uchar> png;
        cv::imencode(".png", bgr, png);
        writeFileAtomic(*image, std::string(png.begin(), png.end()));
    }
    return kExitOk;
}

} // namespace waymark::cli
