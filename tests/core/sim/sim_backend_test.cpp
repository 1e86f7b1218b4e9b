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
