// Depth curve extraction: band median, gap filling, LOWESS, eq. 5 and eq. 6.
#include "depth_scene.hpp"
#include "topo/depth_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace waymark;
using namespace waymark::test;

TEST(Lowess, LineComesBackUnchanged) {
    std::vector<double> xs, ys;
    for (int i = 0; i < 50; ++i) {
        xs.push_back(i * 0.7 + (i % 3) * 0.1); // uneven spacing
        ys.push_back(2.5 - 0.3 * xs.back());
    }
    for (int iterations : {0, 2}) {
        const auto fit = lowess(xs, ys, 9, iterations);
        ASSERT_EQ(fit.size(), ys.size());
        for (size_t i = 0; i < ys.size(); ++i)
            EXPECT_NEAR(fit[i], ys[i], 1e-9) << i;
    }
}

TEST(Lowess, ReducesNoiseAndKeepsTrend) {
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.05);
    std::vector<double> xs, ys, truth;
    for (int i = 0; i < 400; ++i) {
        xs.push_back(i);
        truth.push_back(std::sin(i / 60.0));
        ys.push_back(truth.back() + noise(rng));
    }
    const auto fit = lowess(xs, ys, 25, 2);
    double rawErr = 0, fitErr = 0;
    for (size_t i = 0; i < xs.size(); ++i) {
        rawErr += std::pow(ys[i] - truth[i], 2);
        fitErr += std::pow(fit[i] - truth[i], 2);
    }
    EXPECT_LT(fitErr, 0.2 * rawErr);
}

TEST(Lowess, RobustPassesIgnoreAnOutlier) {
    std::vector<double> xs, ys;
    for (int i = 0; i < 30; ++i) {
        xs.push_back(i);
        ys.push_back(1.0 + 0.1 * i);
    }
    ys[15] += 5.0;
    const auto fit = lowess(xs, ys, 11, 3);
    EXPECT_NEAR(fit[14], 2.4, 1e-6);
    EXPECT_NEAR(fit[16], 2.6, 1e-6);
}

TEST(FillGaps, InteriorGapsUpToTheLimitAreInterpolated) {
    std::vector<double> v{0, 1, 0, 0, 4, 0, 0, 0, 0, 9, 0};
    std::vector<char> ok{0, 1, 0, 0, 1, 0, 0, 0, 0, 1, 0};
    EXPECT_EQ(fillGaps(v, ok, 3), 2);
    EXPECT_DOUBLE_EQ(v[2], 2.0);
    EXPECT_DOUBLE_EQ(v[3], 3.0);
    EXPECT_TRUE(ok[2] && ok[3]);
    EXPECT_FALSE(ok[5] || ok[8]);  // 4 wide: too long
    EXPECT_FALSE(ok[0] || ok[10]); // no extrapolation at the ends
}

TEST(DepthCurve, BandMedianUsesTheRowsAroundTheOpticalCentre) {
    DepthFrame f;
    f.camera.cy = 10.0;
    f.first_row = 5;
    f.depth = cv::Mat1f(12, 3, 0.0f); // image rows 5..16
    for (int r = 0; r < 12; ++r)
        f.depth(r, 0) = 100.0f; // far outside any band: ignored except inside it
    // Band of 3 rows around image row 10 = frame rows 4..6.
    f.depth(4, 1) = 2.0f;
    f.depth(5, 1) = 0.0f; // a gap among them is skipped
    f.depth(6, 1) = 4.0f;
    f.depth(4, 2) = 1.0f;
    f.depth(5, 2) = 7.0f;
    f.depth(6, 2) = 2.0f;
    const auto d = bandMedianDepths(f, 3);
    EXPECT_DOUBLE_EQ(d[0], 100.0);
    EXPECT_DOUBLE_EQ(d[1], 3.0);
    EXPECT_DOUBLE_EQ(d[2], 2.0);
}

TEST(DepthCurve, PlanarWallsAreExactThroughGapsAndSmoothing) {
    // A front wall 3 m ahead: z = 3, x = 3 (u - cx) / fx everywhere, a 15-column gap filled.
    DepthSceneOptions o;
    const std::vector<WallSegment> walls{{{3, -10}, {3, 10}}};
    DepthFrame frame = renderDepthFrame(walls, Pose2(0, 0, 0), o);
    frame.depth.colRange(300, 315).setTo(0.0f);
    const DepthCurve c = extractDepthCurve(frame);
    ASSERT_EQ(c.x.size(), 640u);
    EXPECT_FALSE(c.measured[305]);
    EXPECT_TRUE(c.valid[305]);
    for (int u = 0; u < 640; ++u) {
        ASSERT_TRUE(c.valid[static_cast<size_t>(u)]);
        EXPECT_NEAR(c.z[static_cast<size_t>(u)], 3.0, 1e-4);
        EXPECT_NEAR(c.x[static_cast<size_t>(u)], 3.0 * (u - frame.camera.cx) / frame.camera.fx,
                    1e-4);
    }
    // An oblique wall too: its inverse depth is affine in the column.
    const std::vector<WallSegment> oblique{{{1, 4}, {6, -4}}};
    const DepthCurve d = extractDepthCurve(renderDepthFrame(oblique, Pose2(0, 0, 0), o));
    for (int u = 0; u < 640; u += 7) {
        const size_t i = static_cast<size_t>(u);
        ASSERT_TRUE(d.valid[i]);
        // World point (z, -x) lies on the line through (1, 4) and (6, -4): y = 4 - 1.6 (x - 1).
        EXPECT_NEAR(-d.x[i], 4.0 - 1.6 * (d.z[i] - 1.0), 1e-4) << u;
    }
}

TEST(DepthCurve, LongGapsStayInvalid) {
    DepthSceneOptions o;
    const std::vector<WallSegment> walls{{{3, -10}, {3, 10}}};
    DepthFrame frame = renderDepthFrame(walls, Pose2(0, 0, 0), o);
    frame.depth.colRange(200, 300).setTo(0.0f);
    const DepthCurve c = extractDepthCurve(frame);
    EXPECT_FALSE(c.valid[250]);
    EXPECT_TRUE(c.valid[199] && c.valid[300]);
    EXPECT_NEAR(c.z[199], 3.0, 1e-4);
}

TEST(DepthCurve, HalfWidthOfEquation6) {
    // On the centre line of a 2 m corridor, the edge ray at theta = pi/6 meets the wall 2 m away.
    EXPECT_NEAR(halfWidthFromMinDepth(2.0, kPi / 6.0), 1.0, 1e-12);
}
