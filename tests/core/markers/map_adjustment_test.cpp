// The least-squares join of local maps (map_adjustment) against the spanning-tree join: exact on
// exact measurements, and nearer the truth on noisy ones.
#include "synthetic_marker_world.hpp"

#include "markers/code_visibility.hpp"
#include "markers/global_map.hpp"
#include "markers/map_adjustment.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace waymark;
using namespace waymark::testing;

namespace {

// A corridor 16 m long, 2.2 m wide: a code every 1.5 m on alternate walls, facing in; points
// every 2 m along the centre line.
std::vector<WorldCode> straightCorridorCodes() {
    std::vector<WorldCode> w;
    for (int k = 0; k <= 10; ++k) {
        const bool north = k % 2 == 0;
        w.push_back({"c" + std::to_string(k),
                     Pose2(1.5 * k, north ? 1.1 : -1.1, north ? -kPi / 2 : kPi / 2)});
    }
    return w;
}

std::vector<Pose2> straightCorridorPoints() {
    std::vector<Pose2> p;
    for (int k = 0; k <= 7; ++k)
        p.push_back(Pose2(2.0 * k, 0.0, 0.1 * (k % 3)));
    return p;
}

// Noisy local maps: each code's body-frame pose disturbed as the adjustment's model says.
std::vector<LocalMap> noisyMaps(const std::vector<WorldCode>& world, const std::vector<Pose2>& at,
                                std::mt19937& rng, double scale) {
    std::normal_distribution<double> n(0.0, 1.0);
    const MapAdjustmentParams p;
    std::vector<LocalMap> maps;
    for (size_t i = 0; i < at.size(); ++i) {
        LocalMap m = localMapFromWorld("P" + std::to_string(i + 1), at[i], world, 3.5, 1.4);
        for (MappedCode& c : m.codes) {
            const double d = c.pose.t.norm();
            const Eigen::Vector2d u = c.pose.t / d, v(-u.y(), u.x());
            c.pose.t += scale * ((p.position_sd_m + p.range_sd_per_m * d) * n(rng) * u +
                                 (p.position_sd_m + p.lateral_sd_per_m * d) * n(rng) * v);
            c.pose.theta += scale * p.angle_sd_rad * n(rng);
        }
        maps.push_back(m);
    }
    return maps;
}

// RMS distance between the map's codes and the world's after the best rigid fit (Umeyama).
double codeError(const GlobalMap& g, const std::vector<WorldCode>& world) {
    Eigen::Matrix2Xd est(2, long(g.codes.size())), truth(2, long(g.codes.size()));
    long k = 0;
    for (const WorldCode& w : world)
        if (g.codes.count(w.label)) {
            est.col(k) = g.codes.at(w.label).pose.t;
            truth.col(k) = w.pose.t;
            ++k;
        }
    const Eigen::Matrix3d T = Eigen::umeyama(est, truth, false);
    double sum = 0;
    for (long i = 0; i < k; ++i)
        sum += ((T.topLeftCorner<2, 2>() * est.col(i) + T.topRightCorner<2, 1>()) - truth.col(i))
                   .squaredNorm();
    return std::sqrt(sum / double(k));
}

} // namespace

TEST(MapAdjustment, ExactMeasurementsStayExact) {
    const auto world = straightCorridorCodes();
    const auto at = straightCorridorPoints();
    std::mt19937 rng(1);
    const auto maps = noisyMaps(world, at, rng, 0.0);
    const auto g = assembleGlobalMaps(maps);
    ASSERT_EQ(g.size(), 1u);
    EXPECT_EQ(g[0].codes.size(), world.size());
    // The root's frame is the first point's: every point and code where the world has it.
    const Pose2 root = at[0].inverse();
    for (size_t i = 0; i < at.size(); ++i) {
        const Pose2 want = root * at[i];
        const Pose2 got = g[0].observation_points.at("P" + std::to_string(i + 1));
        EXPECT_NEAR((got.t - want.t).norm(), 0.0, 1e-9);
        EXPECT_NEAR(std::remainder(got.theta - want.theta, 2 * kPi), 0.0, 1e-9);
    }
    EXPECT_NEAR(codeError(g[0], world), 0.0, 1e-9);
}

TEST(MapAdjustment, EveryMeasurementOfASharedCodeCounts) {
    // Two points 2 m apart see code "A" from 1 m and 3 m; the far view is off by 6 cm. Along
    // the tree "A" keeps the near view; adjusted, it moves toward the far one by the inverse
    // variance weights (sd 0.012 m vs 0.028 m: 16 % of the way).
    const std::vector<WorldCode> world = {{"A", Pose2(1.0, 1.0, -kPi / 2)},
                                          {"B", Pose2(-0.5, 1.0, -kPi / 2)}};
    LocalMap nearMap = localMapFromWorld("near", Pose2(0.5, 0.0, 0.0), world, 5.0, 1.5);
    LocalMap farMap = localMapFromWorld("far", Pose2(3.5, 0.5, 0.0), world, 5.0, 1.5);
    for (MappedCode& c : farMap.codes)
        c.pose.t.x() += c.label == "A" ? 0.06 : 0.0;
    const auto tree = assembleGlobalMaps({nearMap, farMap}, GlobalMapMethod::SpanningTree);
    const auto lsq = assembleGlobalMaps({nearMap, farMap});
    ASSERT_EQ(lsq.size(), 1u);
    const Pose2 root = Pose2(0.5, 0.0, 0.0).inverse();
    EXPECT_NEAR((tree[0].codes.at("A").pose.t - (root * world[0].pose).t).norm(), 0.0, 1e-9);
    // Both codes seen from both points: the far map's A is pulled in and B agrees.
    const double moved = (lsq[0].codes.at("A").pose.t - tree[0].codes.at("A").pose.t).norm();
    EXPECT_GT(moved, 0.002);
    EXPECT_LT(moved, 0.03);
}

TEST(MapAdjustment, NoisyCorridorIsNearerTheTruthThanTheTree) {
    const auto world = straightCorridorCodes();
    const auto at = straightCorridorPoints();
    std::mt19937 rng(7);
    double tree = 0.0, lsq = 0.0;
    int better = 0;
    const int trials = 40;
    for (int t = 0; t < trials; ++t) {
        const auto maps = noisyMaps(world, at, rng, 1.0);
        const double e0 =
            codeError(assembleGlobalMaps(maps, GlobalMapMethod::SpanningTree)[0], world);
        const double e1 = codeError(assembleGlobalMaps(maps)[0], world);
        tree += e0 / trials;
        lsq += e1 / trials;
        better += e1 < e0;
    }
    // Measured (40 trials, 8 points, 11 codes, 16 m): tree 16 cm RMS, least squares 2.7 cm.
    EXPECT_LT(lsq, 0.6 * tree) << "tree " << tree << " m, least squares " << lsq << " m";
    EXPECT_GE(better, trials * 9 / 10);
}

TEST(MapAdjustment, AMirroredFaceIsReadAsTheMirror) {
    // Exact local maps of the corridor but one: P3 reads c3's face as its mirror (the face
    // turned to the other side of the line of sight, 2 x the view angle off), as a small code
    // seen near its own height does in some views. P3 is the point nearest c3, so the tree
    // starts c3 at the mirror. The adjustment recognises the mirror and leaves the map exact;
    // read as measured, the mirror bends the map (8 mm RMS over the codes here, and more where
    // one code is all that joins two rooms).
    const auto world = straightCorridorCodes();
    const auto at = straightCorridorPoints();
    std::mt19937 rng(1);
    auto maps = noisyMaps(world, at, rng, 0.0);
    double turned = 0.0;
    for (MappedCode& c : maps[2].codes)
        if (c.label == "c3") {
            const double mirror = mirroredFaceYaw(c.pose.t, c.pose.theta);
            turned = std::abs(std::remainder(mirror - c.pose.theta, 2 * kPi));
            c.pose.theta = mirror;
        }
    ASSERT_GT(turned, 0.5); // seen 15+ degrees off its face: the mirror is far off
    const auto g = assembleGlobalMaps(maps);
    ASSERT_EQ(g.size(), 1u);
    EXPECT_LT(codeError(g[0], world), 1e-6);
    const Pose2 root = at[0].inverse();
    for (size_t i = 0; i < at.size(); ++i) {
        const Pose2 want = root * at[i];
        const Pose2 got = g[0].observation_points.at("P" + std::to_string(i + 1));
        EXPECT_NEAR((got.t - want.t).norm(), 0.0, 1e-6) << "P" << i + 1;
    }
}

TEST(MapAdjustment, AHeadOnFaceWeighsLessThanAnObliqueOne) {
    // P1 and P2 both read A and B; P2 sees A straight on from 2 m and reads its face 3 degrees off
    // (what head-on reads do: 1-8 deg RMS on the samples), every other read exact. The
    // oblique faces and the positions hold P2; the head-on face barely turns it.
    const std::vector<WorldCode> world = {{"A", Pose2(2.0, 1.2, -kPi / 2)},
                                          {"B", Pose2(0.5, 1.2, -kPi / 2)}};
    LocalMap p1 = localMapFromWorld("P1", Pose2(-0.5, 0.0, 0.0), world, 5.0, 1.5);
    LocalMap p2 = localMapFromWorld("P2", Pose2(2.0, -0.8, 0.0), world, 5.0, 1.5);
    ASSERT_EQ(p1.codes.size(), 2u);
    ASSERT_EQ(p2.codes.size(), 2u);
    for (MappedCode& c : p2.codes)
        if (c.label == "A")
            c.pose.theta += 3.0 * kPi / 180;
    const auto head_on = assembleGlobalMaps({p1, p2});
    MapAdjustmentParams uniform;
    uniform.frontal_angle_sd_rad = 0.0;
    // The same adjustment with every face trusted alike, from the same start.
    auto alike = assembleGlobalMaps({p1, p2}, GlobalMapMethod::SpanningTree);
    adjustGlobalMap(alike[0], {p1, p2}, uniform);
    const double want = (Pose2(-0.5, 0.0, 0.0).inverse() * Pose2(2.0, -0.8, 0.0)).theta;
    const double err = std::abs(head_on[0].observation_points.at("P2").theta - want);
    const double errAlike = std::abs(alike[0].observation_points.at("P2").theta - want);
    EXPECT_LT(err, 0.5 * errAlike)
        << "head-on weighed less: " << err << " rad, alike " << errAlike << " rad";
}

TEST(MapAdjustment, AFaceIsChosenAgainOnTheAdjustedRotations) {
    // P2 is joined to P1 through A, whose face P2 reads 0.09 rad off, so the tree turns P2 by
    // that much. M is read by both: P1, first in order, reads M's mirror. On the tree's
    // rotations P2's read and the mirror of P1's are 0.09 rad apart, more than the 0.06 of one
    // solution, so the support ties and P1's mirror is chosen (office-wing's A37 ended 1.07 rad
    // off so). B and C's positions turn P2 back; the faces chosen again on that agree.
    const std::vector<WorldCode> world = {{"A", Pose2(1.0, 1.2, -kPi / 2)},
                                          {"B", Pose2(0.2, 1.2, -kPi / 2)},
                                          {"C", Pose2(1.8, 1.2, -kPi / 2)},
                                          {"M", Pose2(0.6, -1.3, kPi / 2)}};
    LocalMap p1 = localMapFromWorld("P1", Pose2(0.0, 0.0, 0.0), world, 5.0, 1.3);
    LocalMap p2 = localMapFromWorld("P2", Pose2(2.0, 0.0, 0.0), world, 5.0, 1.3);
    ASSERT_EQ(p1.codes.size(), 4u);
    ASSERT_EQ(p2.codes.size(), 4u);
    for (MappedCode& c : p1.codes)
        if (c.label == "M")
            c.pose.theta = mirroredFaceYaw(c.pose.t, c.pose.theta);
    for (MappedCode& c : p2.codes)
        if (c.label == "A")
            c.pose.theta += 0.09;
    const auto tree = assembleGlobalMaps({p1, p2}, GlobalMapMethod::SpanningTree);
    ASSERT_GT(std::abs(tree[0].observation_points.at("P2").theta), 0.08); // turned by A's face
    const auto g = assembleGlobalMaps({p1, p2});
    ASSERT_EQ(g.size(), 1u);
    EXPECT_NEAR(std::remainder(g[0].codes.at("M").pose.theta - kPi / 2, 2 * kPi), 0.0, 0.03);
    EXPECT_NEAR(g[0].observation_points.at("P2").theta, 0.0, 0.03);
    EXPECT_NEAR((g[0].codes.at("M").pose.t - Eigen::Vector2d(0.6, -1.3)).norm(), 0.0, 0.01);
}
