#include "markers/code_detector.hpp"
#include "markers/code_encoder.hpp"
#include "sim/code_render.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace waymark;

// encodeDataMatrix -> renderCodeModules -> drawSymbol -> detectCodes gives the label back,
// with the L corner (solid bars' meeting point) where the drawing put the symbol's
// bottom-left, for upright and rotated placements.
TEST(EncoderRoundTrip, RenderedSymbolsReadBackWithTheLCornerInPlace) {
    const std::string labels[] = {"A01", "B17", "Z99", "W3"};
    int i = 0;
    for (const auto& label : labels) {
        const CodeModules m = encodeDataMatrix(label, 10);
        ASSERT_EQ(m.rows, 10);
        // The finder pattern: solid left column and bottom row.
        for (int k = 0; k < 10; ++k) {
            EXPECT_TRUE(m.isDark(k, 0));
            EXPECT_TRUE(m.isDark(9, k));
        }
        const cv::Mat symbol = renderCodeModules(m, 6, 0);
        const double angle = 0.7 * i, c = std::cos(angle) * 1.2, s = std::sin(angle) * 1.2;
        const cv::Matx33d h = cv::Matx33d(c, -s, 320, s, c, 240, 0, 0, 1) *
                              cv::Matx33d(1, 0, -30, 0, 1, -30, 0, 0, 1);
        cv::Mat image(480, 640, CV_8UC1, cv::Scalar(140));
        drawSymbol(image, symbol, 12, h, 30, 210);
        cv::GaussianBlur(image, image, cv::Size(), 0.7);
        const auto truth = symbolCorners(symbol.size(), h);
        const CodeDetectionResult r = detectCodes(image);
        ASSERT_EQ(r.codes.size(), 1u) << label;
        EXPECT_EQ(r.codes[0].label, label);
        EXPECT_EQ(r.codes[0].rows, 10);
        for (size_t k = 0; k < 4; ++k)
            EXPECT_LT((r.codes[0].corners[k] - truth[k]).norm(), 1.5) << label << " corner " << k;
        ++i;
    }
}
