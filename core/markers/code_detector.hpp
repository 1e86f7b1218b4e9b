#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace waymark {

// Every limit here counts work (regions, attempts), never time: the same image gives the same
// codes on any machine, however busy.
struct CodeDetectorParams {
    // libdmtx regions tried in one candidate. A code is read at its first or second region;
    // clutter (text, grids) yields region after region, each costing a decode.
    int max_regions_per_candidate = 4; // forRobotFrames: 3
    // libdmtx scan locations examined in one candidate crop (each may start an edge follow).
    long max_steps_per_candidate = 3000; // forRobotFrames: 300
    // libdmtx edge strength and shortest edge (as a fraction of the region's short side) on
    // candidate crops; 0 keeps libdmtx's defaults, which fit the corners best.
    int candidate_edge_threshold = 0;
    double min_edge_fraction = 0.0;
    int max_candidates = 12; // best-scored regions handed to libdmtx, at most
    // Candidates are searched on the image scaled by this factor (crops are still taken at full
    // resolution): edges, dilation and contours cost 1/4 at 0.5. Images whose shorter side is
    // below edge_min_side_px are searched at full size.
    double edge_scale = 0.5;
    int edge_min_side_px = 600;
    int max_codes = 0; // stop after this many codes (0: no limit)
    double canny_low = 40.0, canny_high = 120.0;
    int dilate_iterations = 2;       // 3x3 dilations closing the gaps between module edges
    int min_side_px = 12;            // a 10x10 symbol needs at least ~1 px per module
    double max_side_fraction = 0.95; // regions larger than this fraction of the image are clutter
    double min_square_ratio = 0.35;  // short/long side of the region's rotated rectangle
    double min_fill = 0.45;          // blob area over its rotated rectangle's area
    double min_contrast = 30.0;      // grey levels between the 10th and 90th percentiles
    double margin_fraction = 0.25;   // crop margin around a region, as a fraction of its side
    int max_crop_side_px = 360;      // larger crops are shrunk: libdmtx time grows with area
    // Whole-image pass when no candidate decodes, so that photographs whose code is not one
    // clean blob (touching clutter, very large modules) still read.
    bool whole_image_fallback = true;
    bool refine_corners = true;      // sub-pixel corners from the symbol's edges (libdmtx's are
                                     // off by a fraction of a module)
    int fallback_max_regions = 12;   // libdmtx regions tried per whole-image presentation (0: all)
    long fallback_max_steps = 10000; // ... and scan locations examined in it
    int fallback_max_side_px = 640;  // the whole image is downscaled to this longest side
    // When a candidate (or, last, the whole image) does not read: up to this many warps that
    // make its dark blob square (code_rectify.hpp), each handed to libdmtx like a candidate.
    // For symbols in strong perspective, whose shape libdmtx's parallelogram fit misses.
    int rectify_tries = 2;      // forRobotFrames: 0 (the head camera sees codes nearly square on)
    int rectify_candidates = 1; // the best-scored candidates that get rectified, at most
    // Keep only reads a second, independent sampling confirms (code_read_check.hpp).
    bool confirm_reads = true;

    // Returns the settings for the robot's own head camera frames (1280x960, 10x10 codes): no
    // whole-image pass (a frame without a code would scan the whole frame five times), 3
    // regions and 300 scan locations per candidate (a code reads at its first region, near the
    // crop's centre where libdmtx's scan starts; clutter never does). On the benchmark's
    // frames 300 reads what 1,000 does; 100 loses 1 code in 26, 60 loses 6.
    static CodeDetectorParams forRobotFrames();

    bool operator==(const CodeDetectorParams&) const = default;
};

// One decoded DataMatrix symbol. `corners` are full-image pixel coordinates (pixel centres at
// integers, as OpenCV) in libdmtx's fitted-grid order: [0] the corner where the two solid
// finder bars meet (the "L" corner), [1] the far end of the solid bar that runs along the
// symbol's bottom, [2] the corner opposite the L corner, [3] the far end of the solid left bar.
// On screen, for an upright symbol: bottom-left, bottom-right, top-right, top-left, i.e.
// counter-clockwise as a person sees it.
struct DetectedCode {
    std::string label; // the decoded text: byte for byte, or UTF-8 when the symbol has an ECI
    int eci = -1;      // the symbol's first ECI designator (-1: none; code_text.hpp)
    std::array<Eigen::Vector2d, 4> corners;
    double score = 0.0;     // preprocessing score of the region it was read in (0 for fallback)
    int rows = 0, cols = 0; // modules of the symbol, finder pattern included (10x10, ...)
};

struct CodeDetectionResult {
    std::vector<DetectedCode> codes;
    double ms = 0.0;          // wall-clock time of the whole call (measured, never a limit)
    int candidates_tried = 0; // regions handed to libdmtx (each fallback pass counts as one)
    int regions_tried = 0;    // libdmtx regions found and decoded, over all of them
    int unconfirmed = 0;      // reads dropped because a second reading disagreed
};

// A region the preprocessing found, with its score (exposed for tests and benchmarks).
struct CodeCandidate {
    cv::Rect box;       // axis-aligned bounding box in image pixels
    double score = 0.0; // higher first; in (0, 1]
};

// Returns the regions of an 8-bit grey image that look like a code, best first: Canny edges,
// dilation, the bounding box of each external contour, scored by size, squareness, fill and
// grey-level contrast (paper §III-A a).
std::vector<CodeCandidate> findCodeCandidates(const cv::Mat& gray,
                                              const CodeDetectorParams& params = {});

// Reads the DataMatrix codes of an 8-bit grey (or BGR) image: libdmtx on the best candidate
// regions (at most max_candidates, max_regions_per_candidate each), then, when none decodes,
// whole-image passes (fallback_max_regions each); corners refined on the symbol's edges.
// Deterministic: no limit depends on time.
CodeDetectionResult detectCodes(const cv::Mat& gray, const CodeDetectorParams& params = {});

// Returns the version of the libdmtx the decoder runs on (e.g. "0.7.7"), for About boxes.
std::string dmtxLibraryVersion();

} // namespace waymark
