#pragma once

// The fixed set of rendered 1280x960 head camera frames the marker benchmarks share, so that
// DetectCodes, DmtxWholeFrame and ZxingWholeFrame read exactly the same pixels.

#include "sim/head_camera.hpp"
#include "sim/world.hpp"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace waymark::bench {

struct MarkerFrame {
    cv::Mat image;
    std::set<std::string> complete; // labels of codes wholly in view (the decode-rate truth)
    std::set<std::string> drawn;    // labels drawn at all (reads of others are false)
    double nearest_m = 0.0;         // distance to the nearest complete code (0: none)
    std::map<std::string, double> distance_m; // of every complete code
    std::map<std::string, double> angle_rad;  // of every complete code, off its face normal
};

// The benchmark corridor: 10 m x 3 m, 8 codes of 8 cm on its left wall, some in clusters.
World markerBenchWorld();

// The view pose of each frame: distances 0.5-2.5 m, angles up to pi/4, frames with 2-3 codes
// and frames with none. Returns (body pose, head yaw) pairs.
std::vector<std::pair<Pose2, double>> markerBenchPoses(const World& world);

// Returns the 20 frames (rendered once, then cached).
const std::vector<MarkerFrame>& markerBenchFrames();

// Decode-rate bookkeeping for one pass over the frames.
struct DecodeTally {
    int truth = 0, read = 0, false_reads = 0;
    // Counts the labels one reader returned for `frame`.
    void add(const MarkerFrame& frame, const std::vector<std::string>& labels);
    double rate() const { return truth ? double(read) / truth : 0.0; }
};

} // namespace waymark::bench
