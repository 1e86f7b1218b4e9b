// Code placement (paper Appendix A): visibility, reachable places, greedy cover.
#include "markers/code_placement.hpp"

#include <gtest/gtest.h>

#include <random>

namespace waymark {
namespace {

std::vector<PlacementWall> box(double x0, double y0, double x1, double y1) {
    return {{{x0, y0}, {x1, y0}}, {{x1, y0}, {x1, y1}}, {{x1, y1}, {x0, y1}}, {{x0, y1}, {x0, y0}}};
}

TEST(CodePlacement, ReadableWithinRangeAndAngleOnly) {
    const std::vector<PlacementWall> walls = box(0, 0, 10, 4);
    const CodeVisibility vis;               // 2.5 m, 0.3 m, 45 degrees
    const PlacedCode code{{5, 0}, kPi / 2}; // on the bottom wall, facing up
    EXPECT_TRUE(codeReadable(walls, {5, 2.4}, code, vis));
    EXPECT_FALSE(codeReadable(walls, {5, 2.6}, code, vis));  // beyond 2.5 m
    EXPECT_FALSE(codeReadable(walls, {5, 0.25}, code, vis)); // nearer than 0.3 m
    // 45 degrees is the limit: (1.5, 1.5) is on it, (1.6, 1.4) past it.
    EXPECT_TRUE(codeReadable(walls, {6.49, 1.5}, code, vis));
    EXPECT_FALSE(codeReadable(walls, {6.6, 1.4}, code, vis));
    // The face looks up: from below the wall (outside) nothing is read.
    EXPECT_FALSE(codeReadable(walls, {5, -1}, code, vis));
    // A wall across the sight line hides it.
    std::vector<PlacementWall> screened = walls;
    screened.push_back({{4, 1}, {6, 1}});
    EXPECT_FALSE(codeReadable(screened, {5, 2}, code, vis));
}

TEST(CodePlacement, RangeScalesWithTheCodeSide) {
    EXPECT_DOUBLE_EQ(visibilityForCodeSize(0.08).range_m, 2.5);
    EXPECT_DOUBLE_EQ(visibilityForCodeSize(0.16).range_m, 5.0);
    EXPECT_DOUBLE_EQ(visibilityForCodeSize(0.16).max_angle, kPi / 4);
}

TEST(CodePlacement, ReachablePlacesStopAtWallsAndPassDoors) {
    // Two 4 x 3 rooms; the wall between them has a 0.8 m door at y in [1, 1.8].
    std::vector<PlacementWall> walls = box(0, 0, 8, 3);
    walls.push_back({{4, 0}, {4, 1}});
    walls.push_back({{4, 1.8}, {4, 3}});
    const auto both = reachablePlaces(walls, {{1, 1.5}}, 0.25, 0.25);
    // Cells of 0.25 m whose centre is >= 0.25 m from every wall: in each room x centres
    // 0.375 .. 3.625 (14) by y centres 0.375 .. 2.625 (10) = 140, plus the door's cells.
    int left = 0, right = 0, door = 0;
    for (const auto& p : both)
        (p.x() < 3.7 ? left : p.x() > 4.3 ? right : door)++;
    EXPECT_EQ(left, 140);
    EXPECT_EQ(right, 140);
    EXPECT_GT(door, 0);
    // Closing the door leaves the right room unreached.
    walls.push_back({{4, 1}, {4, 1.8}});
    const auto one = reachablePlaces(walls, {{1, 1.5}}, 0.25, 0.25);
    EXPECT_EQ(one.size(), 140u);
    // A seed inside a wall's clearance finds the free cell beside it; one outside the
    // building reaches nothing inside.
    EXPECT_EQ(reachablePlaces(walls, {{0.1, 1.5}}, 0.25, 0.25).size(), 140u);
    for (const auto& p : reachablePlaces(walls, {{-3, 1.5}}, 0.25, 0.25))
        EXPECT_TRUE(p.x() < 0 || p.x() > 8 || p.y() < 0 || p.y() > 3);
}

// Checks the plan's counts against codeReadable, and that every place reads k codes.
void expectFullCover(const std::vector<PlacementWall>& walls,
                     const std::vector<Eigen::Vector2d>& places, const CodePlacement& plan,
                     const CodePlacementParams& params) {
    ASSERT_EQ(plan.counts.size(), places.size());
    EXPECT_EQ(plan.counts, coverageCounts(walls, places, plan.codes, params.visibility));
    for (size_t i = 0; i < places.size(); ++i)
        EXPECT_GE(plan.counts[i], params.k) << "place " << places[i].transpose();
    EXPECT_DOUBLE_EQ(plan.coverage(), 1.0);
}

TEST(CodePlacement, CorridorIsCoveredByCodesAlternatingOnBothWalls) {
    // A 10 m x 2 m corridor (the paper's Fig. 7 case). The places 0.375 m from a wall are the
    // hard ones: a code on their own wall covers them only within +-0.375 m (45 degrees), one
    // on the opposite wall (1.625 m away) within +-1.625 m (45 degrees; the range allows
    // +-1.9 m). So a staggered row on each wall, a code every 3.25 m, covers the corridor:
    // 4 per wall, 8 in all. The greedy cover may take a little more, never fewer than 3 (a
    // code covers at most 3.25 m of the far strip).
    const std::vector<PlacementWall> walls = box(0, 0, 10, 2);
    const auto places = reachablePlaces(walls, {{5, 1}});
    ASSERT_EQ(places.size(), 38u * 6u); // x 0.375..9.625, y 0.375..1.625
    CodePlacementParams params;
    const CodePlacement plan = planCodePlacement(walls, places, params);
    expectFullCover(walls, places, plan, params);
    EXPECT_GE(plan.codes.size(), 3u);
    EXPECT_LE(plan.codes.size(), 8u); // no more than the hand layout
    int bottom = 0, top = 0;
    for (const auto& c : plan.codes) {
        if (std::abs(c.position.y()) < 1e-9) {
            ++bottom;
            EXPECT_NEAR(c.yaw, kPi / 2, 1e-9);
        } else if (std::abs(c.position.y() - 2) < 1e-9) {
            ++top;
            EXPECT_NEAR(c.yaw, -kPi / 2, 1e-9);
        }
    }
    EXPECT_GT(bottom, 0);
    EXPECT_GT(top, 0);
    // Twice covered (neighbouring observation points share codes): more codes, all read.
    params.k = 2;
    const CodePlacement twice = planCodePlacement(walls, places, params);
    expectFullCover(walls, places, twice, params);
    EXPECT_GT(twice.codes.size(), plan.codes.size());
}

TEST(CodePlacement, NoCodeOfAPlanIsRedundant) {
    // An L-shaped pair of rooms: each code of the plan is some place's only code.
    std::vector<PlacementWall> walls = box(0, 0, 6, 4);
    walls.push_back({{3, 0}, {3, 2.5}});
    const auto places = reachablePlaces(walls, {{1, 1}});
    const CodePlacementParams params;
    const CodePlacement plan = planCodePlacement(walls, places, params);
    expectFullCover(walls, places, plan, params);
    for (size_t drop = 0; drop < plan.codes.size(); ++drop) {
        auto fewer = plan.codes;
        fewer.erase(fewer.begin() + long(drop));
        const auto counts = coverageCounts(walls, places, fewer, params.visibility);
        EXPECT_TRUE(std::find(counts.begin(), counts.end(), 0) != counts.end())
            << "code " << drop << " can go";
    }
}

TEST(CodePlacement, MaxCodesStopsEarlyAndReportsTheCoverage) {
    const std::vector<PlacementWall> walls = box(0, 0, 20, 2);
    const auto places = reachablePlaces(walls, {{1, 1}});
    CodePlacementParams params;
    params.max_codes = 2;
    const CodePlacement plan = planCodePlacement(walls, places, params);
    EXPECT_EQ(plan.codes.size(), 2u);
    EXPECT_LT(plan.coverage(), 0.5);
    EXPECT_GT(plan.coverage(), 0.05);
    int covered = 0;
    for (int n : plan.counts)
        covered += n >= 1;
    EXPECT_EQ(plan.covered, covered);
}

TEST(CodePlacement, RandomRoomsAreFullyCoveredWhenEveryPlaceSeesAWall) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> side(2.0, 7.0);
    for (int trial = 0; trial < 10; ++trial) {
        const double w = side(rng), h = std::min(side(rng), 4.5);
        const auto walls = box(0, 0, w, h);
        const auto places = reachablePlaces(walls, {{w / 2, h / 2}});
        ASSERT_FALSE(places.empty());
        const CodePlacementParams params;
        expectFullCover(walls, places, planCodePlacement(walls, places, params), params);
    }
}

TEST(CodePlacement, SnapToWallFacesThePointer) {
    const auto walls = box(0, 0, 4, 3);
    const auto c = snapToWall(walls, {1.2, 0.4});
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->position.x(), 1.2, 1e-12);
    EXPECT_NEAR(c->position.y(), 0.0, 1e-12);
    EXPECT_NEAR(c->yaw, kPi / 2, 1e-12);
    const auto d = snapToWall(walls, {3.9, 2.0});
    ASSERT_TRUE(d);
    EXPECT_NEAR(d->position.x(), 4.0, 1e-12);
    EXPECT_NEAR(std::abs(d->yaw), kPi, 1e-12);
    EXPECT_FALSE(snapToWall({}, {0, 0}));
}

} // namespace
} // namespace waymark
