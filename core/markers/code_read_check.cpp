#include "markers/code_read_check.hpp"

#include "markers/code_encoder.hpp"
#include "markers/dmtx_session.hpp"

#include <opencv2/imgproc.hpp>

#include <string>
#include <vector>

namespace waymark {
namespace {

// Returns the grey level at a sub-pixel position (bilinear), or -1 outside the image.
double sampleAt(const cv::Mat& gray, const cv::Point2d& p) {
    const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
    if (x < 0 || y < 0 || x + 1 >= gray.cols || y + 1 >= gray.rows)
        return -1;
    const double fx = p.x - x, fy = p.y - y;
    auto g = [&](int xx, int yy) { return double(gray.at<std::uint8_t>(yy, xx)); };
    return (1 - fy) * ((1 - fx) * g(x, y) + fx * g(x + 1, y)) +
           fy * ((1 - fx) * g(x, y + 1) + fx * g(x + 1, y + 1));
}

// Decodes a clean rendered symbol; returns its label and size, or an empty label.
DetectedCode decodeClean(const cv::Mat& pixels) {
    DetectedCode out;
    DmtxSession s;
    s.image = dmtxImageCreate(const_cast<unsigned char*>(pixels.data), pixels.cols, pixels.rows,
                              DmtxPack8bppK);
    if (!s.image)
        return out;
    s.decode = dmtxDecodeCreate(s.image, 1);
    if (!s.decode)
        return out;
    dmtxDecodeSetProp(s.decode, DmtxPropFnc1, kDmtxGroupSeparator);
    RegionGuard reg{dmtxRegionFindNext(s.decode, nullptr)}; // a small clean image: no limit
    if (!reg.region)
        return out;
    MessageGuard msg{dmtxDecodeMatrixRegion(s.decode, reg.region, DmtxUndefined)};
    if (!msg.message)
        return out;
    const CodeText text = messageText(*msg.message, reg.region->sizeIdx);
    if (!text.error.empty())
        return out;
    out.label = text.text;
    out.rows = reg.region->symbolRows;
    out.cols = reg.region->symbolCols;
    return out;
}

} // namespace

bool confirmCodeRead(const cv::Mat& gray, const DetectedCode& code, int max_finder_errors) {
    const int rows = code.rows, cols = code.cols;
    if (rows < 8 || cols < 8 || gray.type() != CV_8UC1)
        return false;
    // Unit square (u along the bottom bar from the L corner, v up the left bar) to pixels.
    std::vector<cv::Point2f> unit{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, image;
    for (const auto& c : code.corners)
        image.emplace_back(float(c.x()), float(c.y()));
    const cv::Matx33d h = cv::getPerspectiveTransform(unit, image);
    auto moduleGrey = [&](int r, int c) { // row 0 at the top, column 0 at the left
        const double u = (c + 0.5) / cols, v = (rows - r - 0.5) / rows;
        const cv::Vec3d q = h * cv::Vec3d(u, v, 1.0);
        return sampleAt(gray, {q[0] / q[2], q[1] / q[2]});
    };
    std::vector<double> grey(size_t(rows * cols));
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double g = moduleGrey(r, c);
            if (g < 0)
                return false; // the symbol leaves the image
            grey[size_t(r * cols + c)] = g;
        }
    // Finder pattern: left column and bottom row dark; top row and right column alternate,
    // light where (column, or rows-1-row) is odd... i.e. starting dark at the L bars' ends.
    double dark = 0, light = 0;
    int nd = 0, nl = 0;
    auto finder = [&](int r, int c) -> int { // 1 dark, 0 light, -1 data module
        if (c == 0 || r == rows - 1)
            return 1;
        if (r == 0)
            return c % 2 == 0 ? 1 : 0;
        if (c == cols - 1)
            return (rows - 1 - r) % 2 == 0 ? 1 : 0;
        return -1;
    };
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const int f = finder(r, c);
            if (f == 1)
                dark += grey[size_t(r * cols + c)], ++nd;
            else if (f == 0)
                light += grey[size_t(r * cols + c)], ++nl;
        }
    if (nd == 0 || nl == 0)
        return false;
    dark /= nd, light /= nl;
    if (light - dark < 20)
        return false; // no contrast between the finder's dark and light modules
    const double threshold = 0.5 * (dark + light);
    CodeModules m;
    m.rows = rows, m.cols = cols;
    m.dark.resize(size_t(rows * cols));
    int finderErrors = 0;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const bool d = grey[size_t(r * cols + c)] < threshold;
            m.dark[size_t(r * cols + c)] = d ? 1 : 0;
            const int f = finder(r, c);
            if (f >= 0 && (f == 1) != d)
                ++finderErrors;
        }
    if (finderErrors > max_finder_errors)
        return false;
    const cv::Mat clean = renderCodeModules(m, 6, 2);
    const DetectedCode again = decodeClean(clean);
    return again.label == code.label && again.rows == rows && again.cols == cols;
}

} // namespace waymark
