// The feature extractor (§III-B.3) on ray-cast frames of the eight corridor types and a door.
#include "depth_scene.hpp"
#include "topo/corridor_classifier.hpp"
#include "topo/corridor_features.hpp"

#include <gtest/gtest.h>

#include <sstream>

using namespace waymark;
using namespace waymark::test;

namespace {

FeatureVector truthOf(CorridorType y) {
    return {(y >> 2) & 1, (y >> 1) & 1, y & 1};
}

std::string describe(const CorridorObservation& o) {
    std::ostringstream s;
    s << "features (" << o.features[0] << "," << o.features[1] << "," << o.features[2]
      << ") half_width " << o.half_width;
    if (o.front_distance)
        s << " D_f " << *o.front_distance;
    if (o.left)
        s << " left [" << o.left->z_near << "," << o.left->z_far << "] D_o " << o.left->depth;
    if (o.right)
        s << " right [" << o.right->z_near << "," << o.right->z_far << "] D_o " << o.right->depth;
    if (o.junction_distance)
        s << " junction " << *o.junction_distance;
    return s.str();
}

// True when every confident feature of x agrees with type y.
bool agrees(const FeatureVector& x, CorridorType y) {
    const FeatureVector t = truthOf(y);
    for (int i = 0; i < 3; ++i)
        if (x[static_cast<size_t>(i)] >= 0 &&
            x[static_cast<size_t>(i)] != t[static_cast<size_t>(i)])
            return false;
    return true;
}

CorridorObservation observe(const std::vector<WallSegment>& walls, const Pose2& pose,
                            const DepthSceneOptions& o = {}) {
    return observeCorridor(renderDepthFrame(walls, pose, o));
}

} // namespace

TEST(CorridorFeatures, EveryTypeFromOneCleanView) {
    // The junction square spans 3..5 m ahead, every type is seen whole; the dead end's wall is
    // brought to 4.5 m (beyond 5 m the paper calls the front an outlet; between 2 and 5 m it is
    // not confident).
    for (CorridorType y = 0; y < 8; ++y) {
        const CorridorObservation o =
            observe(junctionLayout(y, 3.0), Pose2(y == 0 ? 0.5 : 0.0, 0, 0));
        const FeatureVector expected = y == 0 ? FeatureVector{0, -1, 0} : truthOf(y);
        EXPECT_EQ(o.features, expected) << corridorTypeName(y) << ": " << describe(o);
        EXPECT_NEAR(o.half_width, 1.0, 0.03) << corridorTypeName(y);
        ASSERT_TRUE(o.lateral_offset && o.heading_error) << corridorTypeName(y);
        EXPECT_NEAR(*o.lateral_offset, 0.0, 0.03);
        EXPECT_NEAR(*o.heading_error, 0.0, 0.01);
        const bool side = (y & 4) || (y & 1);
        if (side) {
            ASSERT_TRUE(o.junction_distance) << corridorTypeName(y);
            EXPECT_NEAR(*o.junction_distance, 4.0, 0.15) << corridorTypeName(y);
        }
        if (y & 4) {
            ASSERT_TRUE(o.left);
            EXPECT_NEAR(o.left->width(), 2.0, 0.2) << describe(o);
        }
        if (y & 1) {
            ASSERT_TRUE(o.right);
            EXPECT_NEAR(o.right->width(), 2.0, 0.2) << describe(o);
        }
        if (y & 2) {
            EXPECT_FALSE(o.front_distance) << corridorTypeName(y) << ": " << describe(o);
        } else {
            ASSERT_TRUE(o.front_distance) << corridorTypeName(y);
            EXPECT_NEAR(*o.front_distance, y == 0 ? 4.5 : 5.0, 0.05);
        }
        if (y == 2) {
            EXPECT_FALSE(o.junction_distance);
        }
    }
}

TEST(CorridorFeatures, DeadEndCloseAheadHidesTheWallsButNotTheFront) {
    // 1.7 m from the end wall of a 2 m corridor the 57° view sees nothing but that wall.
    const CorridorObservation o = observe(junctionLayout(0, 0.0), Pose2(0.3, 0, 0));
    EXPECT_EQ(o.features, (FeatureVector{-1, 0, -1})) << describe(o);
    ASSERT_TRUE(o.front_distance);
    EXPECT_NEAR(*o.front_distance, 1.7, 0.03);
    // 3.5 m away the walls are seen up to it, the front is undecided, the turning point known.
    const CorridorObservation far = observe(junctionLayout(0, 0.0), Pose2(-1.5, 0, 0));
    EXPECT_EQ(far.features, (FeatureVector{0, -1, 0})) << describe(far);
    ASSERT_TRUE(far.junction_distance);
    EXPECT_NEAR(*far.junction_distance, 2.5, 0.1);
}

TEST(CorridorFeatures, OffCentreAndTurnedRobot) {
    // 0.3 m left of the centre line, turned 5° left: offset and heading come out, the features
    // are never wrong (Remark 1's controller keeps the robot about there). Turned so, the view
    // misses the right wall before a right outlet: then no offset and that side -1.
    const double heading = 5.0 * kPi / 180.0;
    for (CorridorType y = 1; y < 8; ++y) {
        const CorridorObservation o = observe(junctionLayout(y, 3.0), Pose2(0, 0.3, heading));
        EXPECT_TRUE(agrees(o.features, y)) << corridorTypeName(y) << ": " << describe(o);
        ASSERT_TRUE(o.heading_error) << corridorTypeName(y);
        EXPECT_NEAR(*o.heading_error, heading, 0.01) << corridorTypeName(y);
        if (!(y & 1)) {
            ASSERT_TRUE(o.lateral_offset) << corridorTypeName(y);
            EXPECT_NEAR(*o.lateral_offset, 0.3, 0.05) << corridorTypeName(y);
            EXPECT_NEAR(o.half_width, 1.0, 0.05) << corridorTypeName(y);
        }
        if (y & 4) {
            EXPECT_EQ(o.features[0], 1) << corridorTypeName(y) << ": " << describe(o);
        }
    }
    // Mirrored: right of the centre line, turned right, the left wall before the outlet is missed.
    const CorridorObservation o = observe(junctionLayout(5, 3.0), Pose2(0, -0.3, -heading));
    EXPECT_TRUE(agrees(o.features, 5)) << describe(o);
    EXPECT_EQ(o.features[2], 1) << describe(o);
    ASSERT_TRUE(o.heading_error);
    EXPECT_NEAR(*o.heading_error, -heading, 0.01);
    const CorridorObservation y6 = observe(junctionLayout(3, 3.0), Pose2(0, -0.3, -heading));
    ASSERT_TRUE(y6.lateral_offset) << describe(y6);
    EXPECT_NEAR(*y6.lateral_offset, -0.3, 0.05);
}

TEST(CorridorFeatures, DoorRecessIsNeverAnOutlet) {
    // An open door 0.9 m wide, 0.6 m deep in a straight corridor (Y2) at several distances, on
    // either side, clean and noisy: never a side outlet, never a wrong feature.
    DepthSceneOptions noisy;
    noisy.noise_per_m2 = 0.0015;
    noisy.gap_probability = 0.02;
    noisy.gap_run_probability = 0.005;
    for (bool leftSide : {true, false}) {
        for (double x = 1.5; x <= 6.0; x += 0.25) {
            for (int k = 0; k < 2; ++k) {
                DepthSceneOptions opt = k == 0 ? DepthSceneOptions{} : noisy;
                opt.seed = static_cast<unsigned>(100 * x) + k;
                const CorridorObservation o =
                    observe(doorRecessLayout(x, leftSide), Pose2(0, 0, 0), opt);
                EXPECT_TRUE(agrees(o.features, 2)) << (leftSide ? "left" : "right") << " door at "
                                                   << x << " noise " << k << ": " << describe(o);
            }
        }
    }
    // Seen whole, the recess is reported as a pattern of its true width; its back is hidden
    // behind the near jamb, so the depth seen is that of the far jamb's corner, L W / z_near.
    const CorridorObservation o = observe(doorRecessLayout(3.0, true), Pose2(0, 0, 0));
    ASSERT_TRUE(o.left) << describe(o);
    EXPECT_NEAR(o.left->width(), 0.9, 0.1);
    EXPECT_NEAR(o.left->depth, 0.3, 0.05);
    EXPECT_NE(o.features[0], 1);
}

TEST(CorridorFeatures, NoisyDriveNeverContradictsTheTruthAndDecides) {
    // Driving towards each junction with Kinect-like noise and dropouts: every confident feature
    // is right, and the progressive classifier ends on the true type.
    DepthSceneOptions opt;
    opt.noise_per_m2 = 0.0015;
    opt.gap_probability = 0.02;
    opt.gap_run_probability = 0.005;
    for (CorridorType y = 0; y < 8; ++y) {
        const double jx = 3.0;
        const bool side = (y & 4) || (y & 1);
        // Stop where the side outlet's near edge would leave the view (the robot turns at the
        // junction); with no side outlet drive until the front wall is 1.7 m ahead.
        const double stop = side ? jx - 2.0 : jx + 2.0 - 1.7;
        // A dead end more than omega_f^H1 away reads as a corridor going on (paper's rule).
        const double start = y == 0 ? jx + 2.0 - 4.9 : -1.5;
        ProgressiveClassifier classifier;
        int step = 0;
        for (double x = start; x <= stop + 1e-9; x += 0.1, ++step) {
            opt.seed = static_cast<unsigned>(1000 * y + step);
            const CorridorObservation o = observe(junctionLayout(y, jx), Pose2(x, 0.05, 0.02), opt);
            EXPECT_TRUE(agrees(o.features, y))
                << corridorTypeName(y) << " at " << x << ": " << describe(o);
            classifier.add(o.features);
        }
        ASSERT_TRUE(classifier.decided()) << corridorTypeName(y);
        EXPECT_EQ(*classifier.decided(), y);
    }
}

TEST(CorridorFeatures, NoWrongFeatureOverPosesAndNoise) {
    // Off-centre (up to 0.25 m), turned (up to 4°), at every distance until the junction's near
    // edge is 2 m ahead (a dead end: its wall 1.7 m ahead), noisy: a feature is right or -1.
    DepthSceneOptions opt;
    opt.noise_per_m2 = 0.0015;
    opt.gap_probability = 0.03;
    opt.gap_run_probability = 0.008;
    int confident = 0, total = 0;
    for (CorridorType y = 0; y < 8; ++y) {
        const bool side = (y & 4) || (y & 1);
        const double jx = 4.0;
        const double stop = side ? jx - 2.0 : jx + 2.0 - 1.7;
        const double start = y == 0 ? jx + 2.0 - 4.9 : -1.0;
        int step = 0;
        for (double offset : {-0.25, 0.0, 0.25}) {
            for (double deg : {-4.0, 0.0, 4.0}) {
                for (double x = start; x <= stop + 1e-9; x += 0.3, ++step) {
                    opt.seed = static_cast<unsigned>(7919 * y + step);
                    const Pose2 pose(x, offset, deg * kPi / 180.0);
                    const CorridorObservation o = observe(junctionLayout(y, jx), pose, opt);
                    EXPECT_TRUE(agrees(o.features, y))
                        << corridorTypeName(y) << " at (" << x << ", " << offset << ", " << deg
                        << "°): " << describe(o);
                    for (int f : o.features)
                        confident += f >= 0;
                    total += 3;
                }
            }
        }
    }
    EXPECT_GT(confident, total / 2); // and mostly confident, not -1 everywhere
}

TEST(CorridorFeatures, BlindViewIsUnconfident) {
    DepthFrame empty = renderDepthFrame({}, Pose2(0, 0, 0));
    const CorridorObservation o = observeCorridor(empty);
    EXPECT_EQ(o.features, (FeatureVector{-1, -1, -1}));
    EXPECT_FALSE(o.lateral_offset);
    EXPECT_FALSE(o.heading_error);
    EXPECT_FALSE(o.front_distance);
}
