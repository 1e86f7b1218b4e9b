#include "sim/scenario.hpp"
#include "sim/sim_backend.hpp"

#include <gtest/gtest.h>

using namespace waymark;

// A daemon simulating for hours trims the ground-truth trace: what is kept answers exactly as
// before, what is gone was older than asked.
TEST(SimBackend, ForgettingOldTruthKeepsTheRecentPoses) {
    const Scenario s = loadScenario(WAYMARK_SOURCE_DIR "/tests/cli/data/tiny.scenario.json");
    SimBackend sim(s, s.seed);
    for (int i = 0; i < 200; ++i) // 10 s at 0.05 s, turning
        sim.drive(0.4, 0.2, 0.05);
    const Pose2 at4 = sim.truePoseAt(4.0), at4half = sim.truePoseAt(4.52),
                at9 = sim.truePoseAt(9.0);
    const std::size_t before = sim.trueTrace().size();
    sim.forgetTruthBefore(4.0);
    EXPECT_LT(sim.trueTrace().size(), before - 70);
    EXPECT_LE(sim.trueTrace().front().first, 4.0);
    EXPECT_GT(sim.trueTrace().front().first, 3.9);
    for (const auto& [t, pose] : {std::pair{4.0, at4}, {4.52, at4half}, {9.0, at9}}) {
        EXPECT_EQ(sim.truePoseAt(t).t, pose.t) << t;
        EXPECT_EQ(sim.truePoseAt(t).theta, pose.theta) << t;
    }
    sim.forgetTruthBefore(100.0); // beyond the clock: the current pose stays
    EXPECT_EQ(sim.trueTrace().size(), 1u);
    EXPECT_EQ(sim.truePoseAt(10.0).t, sim.truePose().t);
}

// A carried robot did not walk: the step to where place() put it is marked, also after old
// truth is forgotten, so evaluation counts neither a path nor a wall crossing for it.
TEST(SimBackend, CarriesAreMarkedInTheTrace) {
    const Scenario s = loadScenario(WAYMARK_SOURCE_DIR "/tests/cli/data/tiny.scenario.json");
    SimBackend sim(s, s.seed);
    for (int i = 0; i < 20; ++i)
        sim.drive(0.4, 0.0, 0.05);
    sim.place(Pose2(5.0, 5.0, 0.0));
    const size_t carry = sim.trueTrace().size() - 1;
    for (int i = 0; i < 20; ++i)
        sim.drive(0.4, 0.0, 0.05);
    EXPECT_TRUE(sim.carriedTo(carry));
    for (size_t i = 1; i < sim.trueTrace().size(); ++i)
        EXPECT_EQ(sim.carriedTo(i), i == carry) << i;
    sim.forgetTruthBefore(0.5);
    const size_t dropped = carry - (sim.trueTrace().size() - 1 - 20);
    size_t marked = 0;
    for (size_t i = 0; i < sim.trueTrace().size(); ++i)
        marked += sim.carriedTo(i);
    EXPECT_EQ(marked, 1u);
    EXPECT_TRUE(sim.carriedTo(carry - dropped));
    EXPECT_EQ(sim.trueTrace()[carry - dropped].second.t, Eigen::Vector2d(5.0, 5.0));
}
