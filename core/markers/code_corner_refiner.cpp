#include "markers/code_corner_refiner.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <optional>
#include <vector>

namespace waymark {
namespace {

// Bilinear grey level at a sub-pixel position (pixel centres at integers); clamped borders.
double sample(const cv::Mat& gray, double x, double y) {
    x = std::clamp(x, 0.0, gray.cols - 1.001);
    y = std::clamp(y, 0.0, gray.rows - 1.001);
    const int x0 = int(x), y0 = int(y);
    const double fx = x - x0, fy = y - y0;
    const double a = gray.at<uchar>(y0, x0), b = gray.at<uchar>(y0, x0 + 1);
    const double c = gray.at<uchar>(y0 + 1, x0), d = gray.at<uchar>(y0 + 1, x0 + 1);
    return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
}

Eigen::Vector2d apply(const cv::Matx33d& h, double u, double v) {
    const cv::Vec3d p = h * cv::Vec3d(u, v, 1);
    return {p[0] / p[2], p[1] / p[2]};
}

// A side of the symbol in its unit grid: points (u, v) = start + t * along, outward normal.
struct Side {
    Eigen::Vector2d start, along, outward;
    bool solid;  // solid finder bar (every module dark) or timing pattern (every other one)
    int modules; // modules along the side
};

// The strongest dark-to-light step going outward across the side at unit-grid point `g`,
// searched within +-0.7 module; nothing when the step is weak.
std::optional<Eigen::Vector2d> edgePoint(const cv::Mat& gray, const cv::Matx33d& h,
                                         const Eigen::Vector2d& g, const Eigen::Vector2d& outward,
                                         double moduleUnit) {
    const Eigen::Vector2d p = apply(h, g.x(), g.y());
    const Eigen::Vector2d q =
        apply(h, g.x() + outward.x() * moduleUnit, g.y() + outward.y() * moduleUnit);
    const double modulePx = (q - p).norm();
    if (modulePx < 1.0)
        return std::nullopt;
    const Eigen::Vector2d n = (q - p) / modulePx;
    const double step = 0.25;
    const int half = int(std::ceil(0.7 * modulePx / step));
    std::vector<double> grad(size_t(2 * half + 1));
    for (int i = -half; i <= half; ++i) {
        const Eigen::Vector2d a = p + n * (i * step - 0.5), b = p + n * (i * step + 0.5);
        grad[size_t(i + half)] = sample(gray, b.x(), b.y()) - sample(gray, a.x(), a.y());
    }
    size_t best = 0;
    for (size_t i = 1; i < grad.size(); ++i)
        if (grad[i] > grad[best])
            best = i;
    if (grad[best] < 8.0 || best == 0 || best + 1 == grad.size())
        return std::nullopt;
    // The edge is the centroid of the gradient's lobe around the peak. Linear interpolation
    // between pixel centres makes the gradient peak at half-integer pixel positions, so a
    // parabola through the peak pulls every edge toward them (up to a quarter pixel, the same in
    // every image of a still scene); the lobe's centroid does not move with the pixel phase
    // (a pixel's grey is the light over its area, so the lobe's sum keeps where the step is).
    const double floor = 0.5 * grad[best];
    size_t lo = best, hi = best;
    while (lo > 0 && grad[lo - 1] > floor)
        --lo;
    while (hi + 1 < grad.size() && grad[hi + 1] > floor)
        ++hi;
    double sum = 0.0, moment = 0.0;
    for (size_t i = lo; i <= hi; ++i) {
        sum += grad[i];
        moment += grad[i] * double(i);
    }
    return p + n * ((moment / sum - half) * step);
}

// Fits a line to the edge points of one side; nothing when too few points were found.
std::optional<cv::Vec4f> fitSide(const cv::Mat& gray, const cv::Matx33d& h, const Side& side) {
    std::vector<cv::Point2f> pts;
    const double moduleUnit = 1.0 / side.modules;
    for (int m = 0; m < side.modules; ++m) {
        if (!side.solid && m % 2 != 0)
            continue; // light timing modules have no outer edge
        // Two samples per module, away from the module's own corners.
        for (const double f : {0.3, 0.7}) {
            const Eigen::Vector2d g = side.start + side.along * ((m + f) * moduleUnit);
            if (const auto e = edgePoint(gray, h, g, side.outward, moduleUnit))
                pts.emplace_back(float(e->x()), float(e->y()));
        }
    }
    if (pts.size() < 4)
        return std::nullopt;
    cv::Vec4f line;
    cv::fitLine(pts, line, cv::DIST_HUBER, 0, 0.01, 0.01);
    return line;
}

std::optional<Eigen::Vector2d> intersect(const cv::Vec4f& a, const cv::Vec4f& b) {
    const Eigen::Vector2d da(a[0], a[1]), pa(a[2], a[3]), db(b[0], b[1]), pb(b[2], b[3]);
    const double cross = da.x() * db.y() - da.y() * db.x();
    if (std::abs(cross) < 1e-6)
        return std::nullopt;
    const Eigen::Vector2d w = pb - pa;
    const double t = (w.x() * db.y() - w.y() * db.x()) / cross;
    return pa + da * t;
}

} // namespace

std::array<Eigen::Vector2d, 4> refineCodeCorners(const cv::Mat& gray,
                                                 const std::array<Eigen::Vector2d, 4>& corners,
                                                 int rows, int cols) {
    if (gray.empty() || gray.type() != CV_8UC1 || rows < 8 || cols < 8)
        return corners;
    // Unit grid as libdmtx fits it: (0,0) the L corner, u along the bottom bar, v up the left.
    const Side sides[4] = {
        {{0, 0}, {1, 0}, {0, -1}, true, cols},  // bottom solid bar
        {{1, 0}, {0, 1}, {1, 0}, false, rows},  // right timing side, dark from the bottom
        {{0, 1}, {1, 0}, {0, 1}, false, cols},  // top timing side, dark from the left
        {{0, 0}, {0, 1}, {-1, 0}, true, rows}}; // left solid bar
    std::array<Eigen::Vector2d, 4> current = corners;
    // Twice: the second pass samples along the already refined sides.
    for (int pass = 0; pass < 2; ++pass) {
        const cv::Point2f unit[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        cv::Point2f img[4];
        for (size_t i = 0; i < 4; ++i)
            img[i] = {float(current[i].x()), float(current[i].y())};
        const cv::Matx33d h = cv::getPerspectiveTransform(unit, img);
        std::optional<cv::Vec4f> lines[4];
        for (int s = 0; s < 4; ++s) {
            lines[s] = fitSide(gray, h, sides[s]);
            if (!lines[s])
                return corners;
        }
        // Corner i lies where its two sides meet: bottom/left, bottom/right, top/right, top/left.
        const int meet[4][2] = {{0, 3}, {0, 1}, {2, 1}, {2, 3}};
        std::array<Eigen::Vector2d, 4> next;
        for (size_t i = 0; i < 4; ++i) {
            const auto p = intersect(*lines[meet[i][0]], *lines[meet[i][1]]);
            if (!p)
                return corners;
            next[i] = *p;
        }
        current = next;
    }
    const double modulePx = (corners[1] - corners[0]).norm() / cols;
    for (size_t i = 0; i < 4; ++i)
        if ((current[i] - corners[i]).norm() > modulePx)
            return corners;
    return current;
}

} // namespace waymark
