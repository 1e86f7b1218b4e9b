#include "markers/code_detector.hpp"

#include "markers/code_corner_refiner.hpp"
#include "markers/code_read_check.hpp"
#include "markers/code_rectify.hpp"
#include "markers/dmtx_session.hpp"

#include <dmtx.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

namespace waymark {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Where a crop sits in the full image: full = offset + (crop pixel + 0.5) * scale - 0.5, so
// pixel centres stay at integers through a resize; or, for a rectified crop, a homography.
struct CropFrame {
    cv::Point2d offset;
    double scale = 1.0;
    std::optional<cv::Matx33d> homography; // crop pixel -> full-image pixel

    // Returns the full-image position of a crop pixel position.
    Eigen::Vector2d toImage(double col, double row) const {
        if (homography) {
            const cv::Vec3d q = *homography * cv::Vec3d(col, row, 1.0);
            return {q[0] / q[2], q[1] / q[2]};
        }
        return {offset.x + (col + 0.5) * scale - 0.5, offset.y + (row + 0.5) * scale - 0.5};
    }
};

bool insidePolygon(const std::array<Eigen::Vector2d, 4>& poly, const Eigen::Vector2d& p) {
    std::vector<cv::Point2f> pts;
    for (const auto& c : poly)
        pts.emplace_back(float(c.x()), float(c.y()));
    return cv::pointPolygonTest(pts, cv::Point2f(float(p.x()), float(p.y())), false) >= 0;
}

Eigen::Vector2d centreOf(const std::array<Eigen::Vector2d, 4>& corners) {
    return (corners[0] + corners[1] + corners[2] + corners[3]) / 4.0;
}

bool alreadyFound(const std::vector<DetectedCode>& codes, const DetectedCode& code) {
    const Eigen::Vector2d c = centreOf(code.corners);
    for (const auto& other : codes)
        if (insidePolygon(other.corners, c))
            return true;
    return false;
}

// Whether libdmtx's scan grid has no location left (its own end test, dmtxscangrid.c).
bool gridExhausted(const DmtxDecode* decode) {
    return decode->grid.extent == 0 || decode->grid.extent < decode->grid.minExtent;
}

// Runs libdmtx on an 8-bit crop, appending new codes to `codes`. Stops after `maxNew` codes (0:
// no limit), `maxRegions` regions (0: no limit) or `maxSteps` scan locations, or when the scan
// grid is done; returns the regions tried. Work, not time: a timeout already past makes
// dmtxRegionFindNext examine one scan location per call, and the calls are counted.
int decodeCrop(const cv::Mat& crop, const CropFrame& frame, int maxNew, double score,
               std::vector<DetectedCode>& codes, int maxRegions, long maxSteps,
               int edgeThreshold = 0, int edgeMin = 0) {
    // dmtxImageCreate keeps the pointer: the buffer must be continuous and outlive the session.
    cv::Mat pixels = crop.isContinuous() ? crop : crop.clone();
    DmtxSession s;
    s.image = dmtxImageCreate(pixels.data, pixels.cols, pixels.rows, DmtxPack8bppK);
    if (!s.image)
        return 0;
    s.decode = dmtxDecodeCreate(s.image, 1);
    if (!s.decode)
        return 0;
    // FNC1 as GS (ASCII 29), the GS1 field separator; without this libdmtx drops it.
    dmtxDecodeSetProp(s.decode, DmtxPropFnc1, kDmtxGroupSeparator);
    // Ignoring weak and short edges lets libdmtx give up on clutter quickly.
    if (edgeThreshold > 0)
        dmtxDecodeSetProp(s.decode, DmtxPropEdgeThresh, edgeThreshold);
    if (edgeMin > 0)
        dmtxDecodeSetProp(s.decode, DmtxPropEdgeMin, edgeMin);
    DmtxTime past;
    past.sec = 0;
    past.usec = 0;
    int found = 0, regions = 0;
    long steps = 0;
    while ((maxNew == 0 || found < maxNew) && (maxRegions == 0 || regions < maxRegions) &&
           steps < maxSteps) {
        ++steps;
        RegionGuard reg{dmtxRegionFindNext(s.decode, &past)};
        if (!reg.region) {
            if (gridExhausted(s.decode))
                return regions;
            continue; // this location held no region
        }
        ++regions;
        MessageGuard msg{dmtxDecodeMatrixRegion(s.decode, reg.region, DmtxUndefined)};
        if (!msg.message)
            continue;
        const CodeText text = messageText(*msg.message, reg.region->sizeIdx);
        if (!text.error.empty())
            continue; // libdmtx made a text of codewords no encoder writes: not a read
        DetectedCode code;
        code.label = text.text;
        code.eci = text.eci;
        code.score = score;
        code.rows = reg.region->symbolRows;
        code.cols = reg.region->symbolCols;
        // fit2raw maps libdmtx's unit grid (origin at the L corner) to raw pixels, whose y axis
        // points up from the bottom row (DmtxFlipNone).
        const double unit[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int i = 0; i < 4; ++i) {
            DmtxVector2 in{unit[i][0], unit[i][1]}, raw{0, 0};
            dmtxMatrix3VMultiply(&raw, &in, reg.region->fit2raw);
            code.corners[size_t(i)] = frame.toImage(raw.X, (pixels.rows - 1) - raw.Y);
        }
        if (alreadyFound(codes, code))
            continue;
        codes.push_back(std::move(code));
        ++found;
    }
    return regions;
}

// One way of presenting an image region to libdmtx.
struct CropVariant {
    double zoom = 1.0; // extra scale after fitting the longest side (2: twice as large)
    double blur = 0.0; // Gaussian sigma in crop pixels; softens jagged 1-bit scans
    int pad_px = 0;    // bright border added around the crop: a quiet zone when the code
                       // touches the region's edge
};

// Returns `roi` of `gray` scaled so its longest side is at most maxSide (then times
// variant.zoom), blurred and padded as `variant` says, with the frame mapping it back.
cv::Mat cropForDmtx(const cv::Mat& gray, const cv::Rect& roi, int maxSide,
                    const CropVariant& variant, CropFrame& frame) {
    const int longest = std::max(roi.width, roi.height);
    const double fit = longest > maxSide ? double(maxSide) / longest : 1.0;
    const double k = fit * variant.zoom;
    cv::Mat crop = gray(roi);
    double sx = 1.0, sy = 1.0;
    if (std::abs(k - 1.0) > 1e-9) {
        cv::Mat resized;
        const cv::Size size(std::max(1, int(std::lround(roi.width * k))),
                            std::max(1, int(std::lround(roi.height * k))));
        cv::resize(crop, resized, size, 0, 0, k < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
        sx = double(roi.width) / size.width;
        sy = double(roi.height) / size.height;
        crop = resized;
    }
    if (variant.blur > 0) {
        cv::Mat blurred;
        cv::GaussianBlur(crop, blurred, cv::Size(), variant.blur);
        crop = blurred;
    }
    // Size rounding makes the two axes' scales differ a little; one mean scale is within a
    // fraction of a pixel over a crop.
    frame.scale = 0.5 * (sx + sy);
    frame.offset = {double(roi.x) - variant.pad_px * frame.scale,
                    double(roi.y) - variant.pad_px * frame.scale};
    if (variant.pad_px > 0) {
        double lo = 0, hi = 255;
        cv::minMaxLoc(crop, &lo, &hi);
        cv::Mat padded;
        cv::copyMakeBorder(crop, padded, variant.pad_px, variant.pad_px, variant.pad_px,
                           variant.pad_px, cv::BORDER_CONSTANT, cv::Scalar(hi));
        crop = padded;
    }
    return crop;
}

// The grey-level spread (10th to 90th percentile) of a region and its fraction of dark
// pixels: a code is high-contrast and roughly half dark.
void histogramStats(const cv::Mat& roi, double& contrast, double& darkFraction) {
    int hist[256] = {0};
    for (int y = 0; y < roi.rows; ++y) {
        const uchar* p = roi.ptr<uchar>(y);
        for (int x = 0; x < roi.cols; ++x)
            ++hist[p[x]];
    }
    const double n = double(roi.total());
    double acc = 0;
    int p10 = 0, p90 = 255;
    bool have10 = false;
    for (int v = 0; v < 256; ++v) {
        acc += hist[v];
        if (!have10 && acc >= 0.1 * n) {
            p10 = v;
            have10 = true;
        }
        if (acc >= 0.9 * n) {
            p90 = v;
            break;
        }
    }
    contrast = p90 - p10;
    const int mid = (p10 + p90) / 2;
    double dark = 0;
    for (int v = 0; v <= mid; ++v)
        dark += hist[v];
    darkFraction = dark / n;
}

cv::Mat toGray(const cv::Mat& image) {
    if (image.type() == CV_8UC1)
        return image;
    cv::Mat gray;
    if (image.channels() == 3)
        cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
    else if (image.channels() == 4)
        cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
    else
        image.convertTo(gray, CV_8U);
    return gray;
}

// Hands libdmtx `roi` warped so its code-like blob is square (code_rectify.hpp), for symbols in
// strong perspective; stops at the first rectification that reads.
void tryRectified(const cv::Mat& gray, const cv::Rect& roi, const CodeDetectorParams& params,
                  double score, CodeDetectionResult& result) {
    const int side = std::clamp(std::max(roi.width, roi.height), 120, params.max_crop_side_px);
    for (const RectifiedCrop& r : rectifyRegion(gray, roi, side, params.rectify_tries)) {
        CropFrame frame;
        frame.homography = r.toImage;
        ++result.candidates_tried;
        const size_t before = result.codes.size();
        result.regions_tried +=
            decodeCrop(r.image, frame, 1, score, result.codes, params.max_regions_per_candidate,
                       params.max_steps_per_candidate);
        if (result.codes.size() > before)
            return;
    }
}

} // namespace

CodeDetectorParams CodeDetectorParams::forRobotFrames() {
    CodeDetectorParams p;
    p.whole_image_fallback = false;
    p.rectify_tries = 0;
    p.max_regions_per_candidate = 3;
    p.max_steps_per_candidate = 300;
    return p;
}

std::vector<CodeCandidate> findCodeCandidates(const cv::Mat& image,
                                              const CodeDetectorParams& params) {
    const cv::Mat gray = toGray(image);
    std::vector<CodeCandidate> out;
    if (gray.empty())
        return out;
    // Candidates on a smaller image when it is large: module edges of a code the robot can
    // read are still a few pixels apart there.
    double k = 1.0;
    if (params.edge_scale > 0 && params.edge_scale < 1.0 &&
        std::min(gray.cols, gray.rows) >= params.edge_min_side_px)
        k = params.edge_scale;
    cv::Mat small = gray;
    if (k < 1.0)
        cv::resize(gray, small, cv::Size(), k, k, cv::INTER_AREA);
    cv::Mat edges;
    cv::Canny(small, edges, params.canny_low, params.canny_high);
    // Module edges are a few pixels apart: dilation fuses a symbol into one solid blob.
    cv::dilate(edges, edges, cv::Mat(), cv::Point(-1, -1), params.dilate_iterations);
    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hierarchy;
    // Every blob's outer boundary, also of blobs inside another's hole (a code on a phone's
    // screen, a label inside a frame): RETR_CCOMP puts those at the top level too.
    cv::findContours(edges, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
    const double maxW = params.max_side_fraction * gray.cols;
    const double maxH = params.max_side_fraction * gray.rows;
    const cv::Rect whole(0, 0, gray.cols, gray.rows);
    for (size_t ci = 0; ci < contours.size(); ++ci) {
        if (hierarchy[ci][3] >= 0)
            continue; // a hole's boundary, not a blob's
        const auto& contour = contours[ci];
        const cv::Rect smallBox = cv::boundingRect(contour);
        // Back to full resolution, one small pixel of slack on each side.
        const cv::Rect box = k < 1.0 ? cv::Rect(int(std::floor((smallBox.x - 1) / k)),
                                                int(std::floor((smallBox.y - 1) / k)),
                                                int(std::ceil((smallBox.width + 2) / k)),
                                                int(std::ceil((smallBox.height + 2) / k))) &
                                           whole
                                     : smallBox;
        if (std::min(smallBox.width, smallBox.height) < params.min_side_px * k)
            continue;
        if (box.width > maxW && box.height > maxH)
            continue;
        // The rotated rectangle keeps squareness and fill independent of the code's rotation.
        const cv::RotatedRect rr = cv::minAreaRect(contour);
        const double lo = std::min(rr.size.width, rr.size.height);
        const double hi = std::max(rr.size.width, rr.size.height);
        if (hi <= 0)
            continue;
        const double square = lo / hi;
        if (square < params.min_square_ratio)
            continue;
        const double fill = cv::contourArea(contour) / (lo * hi);
        if (fill < params.min_fill)
            continue;
        double contrast = 0, dark = 0;
        histogramStats(gray(box), contrast, dark);
        if (contrast < params.min_contrast)
            continue;
        const double size = std::min(1.0, lo / k / 40.0);
        const double hist = std::min(1.0, contrast / 100.0) * (1.0 - std::abs(dark - 0.5));
        out.push_back({box, size * square * std::min(1.0, fill) * hist});
    }
    std::sort(out.begin(), out.end(),
              [](const CodeCandidate& a, const CodeCandidate& b) { return a.score > b.score; });
    return out;
}

std::string dmtxLibraryVersion() {
    return dmtxVersion();
}

CodeDetectionResult detectCodes(const cv::Mat& image, const CodeDetectorParams& params) {
    const auto t0 = Clock::now();
    CodeDetectionResult result;
    const cv::Mat gray = toGray(image);
    if (gray.empty())
        return result;
    const auto enough = [&] {
        return params.max_codes > 0 && int(result.codes.size()) >= params.max_codes;
    };

    const std::vector<CodeCandidate> candidates = findCodeCandidates(gray, params);
    const cv::Rect whole(0, 0, gray.cols, gray.rows);
    int rectified = 0;
    for (const auto& cand : candidates) {
        if (result.candidates_tried >= params.max_candidates || enough())
            break;
        const Eigen::Vector2d centre(cand.box.x + 0.5 * cand.box.width,
                                     cand.box.y + 0.5 * cand.box.height);
        // A region inside a code already read is that code again (or part of it).
        bool seen = false;
        for (const auto& c : result.codes)
            seen = seen || insidePolygon(c.corners, centre);
        if (seen)
            continue;
        // libdmtx needs a quiet zone around the symbol to find its finder pattern.
        const int margin =
            std::max(4, int(params.margin_fraction * std::max(cand.box.width, cand.box.height)));
        const cv::Rect roi = cv::Rect(cand.box.x - margin, cand.box.y - margin,
                                      cand.box.width + 2 * margin, cand.box.height + 2 * margin) &
                             whole;
        CropFrame frame;
        // Regions clipped by the image border lose their quiet zone: pad them back.
        const bool clipped =
            roi.width < cand.box.width + 2 * margin || roi.height < cand.box.height + 2 * margin;
        const CropVariant variant{1.0, 0.0, clipped ? margin : 0};
        const cv::Mat crop = cropForDmtx(gray, roi, params.max_crop_side_px, variant, frame);
        ++result.candidates_tried;
        // The symbol's solid bars are about as long as the region's short side.
        const int edgeMin =
            int(params.min_edge_fraction * std::min(cand.box.width, cand.box.height) / frame.scale);
        const size_t before = result.codes.size();
        result.regions_tried +=
            decodeCrop(crop, frame, 1, cand.score, result.codes, params.max_regions_per_candidate,
                       params.max_steps_per_candidate, params.candidate_edge_threshold, edgeMin);
        if (result.codes.size() == before && params.rectify_tries > 0 &&
            rectified < params.rectify_candidates) {
            ++rectified;
            tryRectified(gray, roi, params, cand.score, result);
        }
    }

    if (result.codes.empty() && params.whole_image_fallback) {
        // libdmtx's edge following is sensitive to module size and to jagged edges: what one
        // presentation misses another often reads. Cheapest first, each with its own count of
        // regions.
        const int longest = std::max(gray.cols, gray.rows);
        const int pad = std::max(8, longest / 16);
        std::vector<CropVariant> variants{{1.0, 0.0, pad}, {1.0, 1.0, pad}, {0.5, 0.0, pad / 2}};
        if (longest <= 400)
            variants.push_back({2.0, 0.0, 2 * pad}); // small modules
        variants.push_back({1.0 / 3.0, 0.0, pad / 3});
        for (size_t i = 0; i < variants.size() && result.codes.empty(); ++i) {
            CropFrame frame;
            const cv::Mat crop =
                cropForDmtx(gray, whole, params.fallback_max_side_px, variants[i], frame);
            ++result.candidates_tried;
            result.regions_tried +=
                decodeCrop(crop, frame, std::max(0, params.max_codes), 0.0, result.codes,
                           params.fallback_max_regions, params.fallback_max_steps);
        }
        // Last, the whole image seen square: a tight crop of a slanted symbol.
        if (result.codes.empty() && params.rectify_tries > 0)
            tryRectified(gray, whole, params, 0.0, result);
    }
    if (params.refine_corners)
        for (auto& code : result.codes)
            code.corners = refineCodeCorners(gray, code.corners, code.rows, code.cols);
    if (params.confirm_reads) {
        // A wrong label sends the robot elsewhere: worse than no read.
        const auto kept =
            std::remove_if(result.codes.begin(), result.codes.end(),
                           [&](const DetectedCode& c) { return !confirmCodeRead(gray, c); });
        result.unconfirmed = int(result.codes.end() - kept);
        result.codes.erase(kept, result.codes.end());
    }
    result.ms = msSince(t0);
    return result;
}

} // namespace waymark
