// Segmentation of the x curve into Flat / Falling / Rising spans (§III-B.2).
#include "depth_scene.hpp"
#include "topo/curve_segmentation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace waymark;
using namespace waymark::test;

namespace {

// Appends `columns` points from (z0, x0) to (z1, x1), the last one excluded.
void piece(DepthCurve& c, double z0, double x0, double z1, double x1, int columns) {
    for (int i = 0; i < columns; ++i) {
        const double t = static_cast<double>(i) / columns;
        c.z.push_back(z0 + t * (z1 - z0));
        c.x.push_back(x0 + t * (x1 - x0));
        c.measured.push_back(1);
        c.valid.push_back(1);
    }
}

// The left side of Fig. 3(b): wall AB, occlusion edge BC, the outlet's far wall CD, the wall on.
DepthCurve leftOutletCurve() {
    DepthCurve c;
    piece(c, 2.0, -1.0, 3.0, -1.0, 60);  // AB: along the wall
    piece(c, 3.0, -1.0, 5.0, -1.67, 6);  // BC: the depth jumps along the ray past B
    piece(c, 5.0, -1.67, 5.0, -1.0, 40); // CD: the side corridor's far wall, across
    piece(c, 5.0, -1.0, 8.0, -1.0, 40);  // the wall beyond the outlet
    return c;
}

std::vector<Slope> slopes(const std::vector<CurveSpan>& spans) {
    std::vector<Slope> s;
    for (const CurveSpan& span : spans)
        s.push_back(span.slope);
    return s;
}

} // namespace

TEST(CurveSegmentation, LeftOutletReadsFlatFallingRisingFlat) {
    const DepthCurve c = leftOutletCurve();
    EXPECT_NEAR(estimateCorridorAxis(c), 0.0, 0.01);
    const auto spans = segmentCurve(c);
    ASSERT_EQ(slopes(spans),
              (std::vector<Slope>{Slope::Flat, Slope::Falling, Slope::Rising, Slope::Flat}));
    // Contiguous, covering every column, the breaks near the corners.
    EXPECT_EQ(spans.front().first, 0);
    EXPECT_EQ(spans.back().last, static_cast<int>(c.x.size()) - 1);
    for (size_t i = 1; i < spans.size(); ++i)
        EXPECT_EQ(spans[i].first, spans[i - 1].last + 1);
    EXPECT_NEAR(spans[0].last, 60, 12);
    EXPECT_NEAR(spans[2].first, 66, 12);
    EXPECT_NEAR(spans[3].first, 106, 12);
}

TEST(CurveSegmentation, NoiseBlipsMergeIntoTheirSpan) {
    DepthCurve c;
    piece(c, 2.0, -1.0, 6.0, -1.0, 100);
    c.x[50] -= 0.04; // a 4 cm spike on one column
    const auto spans = segmentCurve(c);
    ASSERT_EQ(spans.size(), 1u);
    EXPECT_EQ(spans[0].slope, Slope::Flat);
}

TEST(CurveSegmentation, ParallelWallsAreFlatAtAnyDistanceAndHeading) {
    // A robot turned 8° left sees both walls of a straight corridor turned right; in x over the
    // column the far wall points would slope steeply, in the (z, x) plane they do not.
    DepthSceneOptions o;
    const std::vector<WallSegment> walls{{{-5, 1}, {30, 1}}, {{-5, -1}, {30, -1}}};
    const double heading = 8.0 * kPi / 180.0;
    DepthCurve c;
    {
        const DepthFrame f = renderDepthFrame(walls, Pose2(0, 0, heading), o);
        c = extractDepthCurve(f);
    }
    EXPECT_NEAR(estimateCorridorAxis(c), heading, 0.005);
    const auto spans = segmentCurve(c);
    ASSERT_GE(spans.size(), 2u);
    for (const CurveSpan& s : spans)
        EXPECT_EQ(s.slope, Slope::Flat) << s.first << ".." << s.last;
}

TEST(CurveSegmentation, SpansSkipInvalidColumns) {
    DepthCurve c;
    piece(c, 2.0, -1.0, 6.0, -1.0, 40);
    piece(c, 0, 0, 0, 0, 10);
    for (int i = 40; i < 50; ++i)
        c.valid[static_cast<size_t>(i)] = c.measured[static_cast<size_t>(i)] = 0;
    piece(c, 6.0, 1.0, 2.0, 1.0, 40);
    const auto spans = segmentCurve(c);
    ASSERT_EQ(spans.size(), 2u);
    EXPECT_EQ(spans[0].last, 39);
    EXPECT_EQ(spans[1].first, 50);
    EXPECT_EQ(spans[1].slope, Slope::Flat);
}
