#include "code_render.hpp"
#include "markers/code_corner_refiner.hpp"

#include <dmtx.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace waymark;
using namespace waymark::testing;

namespace {

// An upright symbol with `module` px per module whose left/top outer edge lies at pixel-edge
// coordinate (x0, y0), each pixel the exact mean of the light over its area (drawn 20x finer,
// averaged), then blurred: what a camera's pixels see. Returns the image and the true corners
// (DetectedCode order, pixel centres at integers).
RenderedCode areaSampledSymbol(const SymbolImage& sym, int module, double x0, double y0,
                               double blur) {
    constexpr int K = 20;
    const int side = 64;
    cv::Mat fine(side * K, side * K, CV_8UC1, cv::Scalar(210));
    const int fx = int(std::lround(x0 * K)), fy = int(std::lround(y0 * K));
    for (int r = 0; r < sym.rows; ++r)
        for (int c = 0; c < sym.cols; ++c) {
            // sym.pixels has 1 px per module here.
            if (sym.pixels.at<uchar>(r, c) >= 128)
                continue;
            cv::rectangle(
                fine, cv::Rect(fx + c * module * K, fy + r * module * K, module * K, module * K),
                cv::Scalar(30), cv::FILLED);
        }
    RenderedCode out;
    cv::resize(fine, out.image, cv::Size(side, side), 0, 0, cv::INTER_AREA);
    cv::GaussianBlur(out.image, out.image, cv::Size(), blur);
    const double l = fx / double(K) - 0.5, t = fy / double(K) - 0.5;
    const double w = sym.cols * module, h = sym.rows * module;
    out.corners = {Eigen::Vector2d(l, t + h), Eigen::Vector2d(l + w, t + h),
                   Eigen::Vector2d(l + w, t), Eigen::Vector2d(l, t)};
    return out;
}

} // namespace

// Small modules (3 px, a code about 2.5 m away) at 40 sub-pixel phases: the refined corners
// stay within 0.2 px of the truth, 0.08 px RMS (measured 0.18 and 0.074). The gradient's
// parabola peak, used before, sits at half-integer positions between pixel centres: it pulled
// corners by up to 0.5 px here (0.24 px RMS), the same in every image of a still scene, and a
// head-on face read from such corners turned by up to 0.1 rad. What is left comes from the modules
// next to each edge.
TEST(CodeCornerRefiner, CornersDoNotFollowThePixelPhase) {
    const SymbolImage sym = encodeSymbol("A01", DmtxSymbol12x12, 1);
    double worst = 0.0, sq = 0.0;
    int n = 0;
    for (int px = 0; px < 10; ++px)
        for (int py = 0; py < 10; py += 3) {
            const double x0 = 14.0 + px / 10.0, y0 = 15.0 + py / 10.0;
            const RenderedCode r = areaSampledSymbol(sym, 3, x0, y0, 0.8);
            std::array<Eigen::Vector2d, 4> start = r.corners;
            // libdmtx's corners are off by a fraction of a module.
            const Eigen::Vector2d off[4] = {{0.4, -0.3}, {-0.3, -0.5}, {0.2, 0.4}, {-0.5, 0.3}};
            for (size_t i = 0; i < 4; ++i)
                start[i] += off[i];
            const auto refined = refineCodeCorners(r.image, start, sym.rows, sym.cols);
            for (size_t i = 0; i < 4; ++i) {
                const double e = (refined[i] - r.corners[i]).norm();
                worst = std::max(worst, e);
                sq += e * e;
                ++n;
                EXPECT_LT(e, 0.2) << "corner " << i << " at phase (" << px << ", " << py << ")";
            }
        }
    const double rms = std::sqrt(sq / n);
    EXPECT_LT(rms, 0.08);
    std::cout << "corner error over 40 phases: worst " << worst << " px, RMS " << rms << " px\n";
}
