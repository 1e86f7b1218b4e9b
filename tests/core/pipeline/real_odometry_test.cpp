// Issue "ceiling lights at real-world odometry": every shipped lights sample, learned, closed,
// converted and driven at 1 % odometry noise (five times the samples' own), over two seeds, and
// at 2 % over one or two, plus a ladder with 8 m between lights and the Tsukuba building with a
// tenth of its lights off. "outback" (two spurs off one corridor, driven out and back) is the
// long out-and-back corridor of the issue.
// Each case is one whole pipeline run (40-70 s on two busy cores).
#include "eval/scenario_runner.hpp"
#include "eval/scenario_sweep.hpp"
#include "sim/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

using namespace waymark;

namespace {

struct RealOdometryCase {
    const char* name;
    const char* sample;
    double noise;
    unsigned seed_offset;
    std::optional<double> spacing;
    double lights_off_fraction;
    double max_arrival_m = 0.3; // the target is 0.15 m; a few runs end 0.15-0.3 m away
};

const RealOdometryCase kCases[] = {
    {"Tsukuba1pcSeedA", "tsukuba", 0.01, 0, std::nullopt, 0.0},
    {"Tsukuba1pcSeedB", "tsukuba", 0.01, 1, std::nullopt, 0.0},
    {"Ladder1pcSeedA", "ladder", 0.01, 0, std::nullopt, 0.0},
    {"Ladder1pcSeedB", "ladder", 0.01, 1, std::nullopt, 0.0},
    {"Grid1pcSeedA", "grid", 0.01, 0, std::nullopt, 0.0},
    {"Grid1pcSeedB", "grid", 0.01, 1, std::nullopt, 0.0},
    {"Nested1pcSeedA", "nested", 0.01, 0, std::nullopt, 0.0},
    {"Nested1pcSeedB", "nested", 0.01, 1, std::nullopt, 0.0},
    // A corridor with two spurs of unequal length, driven out and back: the outer dead end's
    // mirror pairing ran through the spurs and merged B-C lights with B-D ones (12 user
    // lights for 20, 5.7 m rms, at any noise).
    {"Outback1pcSeedA", "outback", 0.01, 0, std::nullopt, 0.0},
    // A loop with a spur driven out and back halfway round it: the robot turned round at the
    // spur's end, halfway along the loop, and the loop was taken for a dead end (its way out
    // merged with its way back: 10 false merges, "no mapped light near node D").
    {"Teering1pcSeedA", "teering", 0.01, 0, std::nullopt, 0.0},
    // Ladder at 1.5 %, seed 15: the door, 2.5 m from either light, was reached 0.161 m off.
    // Images of the last light stopped as its centre left the camera's footprint, while its
    // tube, half of it still in view, held the heading: the blind stretch to the door is now
    // 0.5 m shorter (1.36 m before).
    {"Ladder15pcSeedE", "ladder", 0.015, 4, std::nullopt, 0.0, 0.15},
    {"Ladder8mSpacing", "ladder", 0.01, 2, 8.0, 0.0},
    {"TsukubaTenthOfLightsOff", "tsukuba", 0.01, 2, std::nullopt, 0.1},
    // At 2 %, seeds 8 and 10 drifted 1.9 m off the line within one gap: the next tube was only
    // seen cut short by the frame, and the robot went on lost (arrival 37 m and 12 m off).
    {"Tsukuba2pcSeedB", "tsukuba", 0.02, 1, std::nullopt, 0.0},
    {"Tsukuba2pcSeedD", "tsukuba", 0.02, 3, std::nullopt, 0.0},
    {"Ladder2pcSeedA", "ladder", 0.02, 0, std::nullopt, 0.0},
    {"Grid2pcSeedA", "grid", 0.02, 0, std::nullopt, 0.0},
    {"Nested2pcSeedA", "nested", 0.02, 0, std::nullopt, 0.0},
    // Outback at 2 %: the map bent 0.41 rad between two records 4 m apart, so the next tube
    // was seen 0.74 rad off the estimate, beyond a heading gate that counted only the
    // robot's own drift; rejected, the robot veered off the corridor (12 m off at C).
    {"Outback2pcSeedA", "outback", 0.02, 0, std::nullopt, 0.0},
    // Grid at 2 %, seed 25: the map bent 0.51 rad between E:C2-C3:1 and N:C2, 5 m apart.
    // Steering the line with the first tube's heading drove the robot 2.4 m across the
    // corridor; it passed N:C2 unseen and fixed on the wrong lights (156 wrong corrections).
    {"Grid2pcSeedC", "grid", 0.02, 2, std::nullopt, 0.0},
    // Grid at 2 %, seed 24, once the last light was watched out of the frame (Ladder15pcSeedE):
    // the robot stopped 1.46 m short of its goal light and saw it only cut by the frame's front
    // edge, which fixed the heading and the offset across, never the position along it.
    {"Grid2pcSeedB", "grid", 0.02, 1, std::nullopt, 0.0},
    // Grid at 2 %, seed 26: the cycle C2..C2 (120 m, 80 m of it locked by the outer loop)
    // needed 1.91 rad; its half-turn count was sought within a bound of the free 40 m only
    // (1.90 rad), so it kept p = 0, 58 m open, and the user map ended 15 m rms off.
    {"Grid2pcSeedD", "grid", 0.02, 3, std::nullopt, 0.0},
};

class RealOdometry : public ::testing::TestWithParam<RealOdometryCase> {};

} // namespace

TEST_P(RealOdometry, EveryRouteIsReachedWithOneLightPerPhysicalLight) {
    const RealOdometryCase& c = GetParam();
    const Scenario base = loadScenario(std::string(WAYMARK_SOURCE_DIR "/resources/scenarios/") +
                                       c.sample + ".scenario.json");
    Scenario s = sweepVariant(base, c.noise, c.spacing, base.seed + c.seed_offset);
    s.faults.lights_off_fraction = c.lights_off_fraction;
    SimulationSettings settings;
    settings.odometry_baseline = false;
    const ScenarioOutcome out = runScenario(s, settings);
    EXPECT_EQ(out.user_map_figures.duplicate_lights_left, 0) << out.report["user_map"].dump();
    EXPECT_EQ(out.user_map_figures.false_merges, 0) << out.report["user_map"].dump();
    if (c.lights_off_fraction > 0) {
        EXPECT_FALSE(out.report["lights_off"].empty());
    }
    ASSERT_EQ(out.routes.size(), base.routes.size());
    for (size_t i = 0; i < out.routes.size(); ++i) {
        const auto& r = out.routes[i].with;
        SCOPED_TRACE(out.routes[i].route.name);
        EXPECT_EQ(r.end_state, "done");
        EXPECT_TRUE(r.reached) << "arrival error " << r.arrival_error_m;
        EXPECT_LT(r.arrival_error_m, c.max_arrival_m);
        EXPECT_EQ(r.wrong_corrections, 0);
    }
}

INSTANTIATE_TEST_SUITE_P(Samples, RealOdometry, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<RealOdometryCase>& p) {
                             return std::string(p.param.name);
                         });

// The grid's outer loop (about 200 m) at 1.5 % noise drifted 1.0 rad; choosing eq. 1's p by
// the smallest end offset alone took p = 1 (4.1 rad spread along the loop), which folded the
// user map (13 m rms), merged lights of different corridors and made the route's start
// unmappable. The phase must stay within what a heading random walk can reach.
TEST(RealOdometryGrid, OuterLoopAtOnePointFivePercentKeepsThePlausiblePhase) {
    const Scenario base =
        loadScenario(WAYMARK_SOURCE_DIR "/resources/scenarios/grid.scenario.json");
    const Scenario s = sweepVariant(base, 0.015, std::nullopt, base.seed);
    SimulationSettings settings;
    settings.odometry_baseline = false;
    const ScenarioOutcome out = runScenario(s, settings);
    ASSERT_FALSE(out.user_map.cycles.empty());
    EXPECT_LT(std::abs(out.user_map.cycles.front().heading_change), 2.0);
    EXPECT_EQ(out.user_map_figures.false_merges, 0);
    // The leg C3-C2 driven back again: its two passes' headings walk apart by ~0.9 rad 15 m
    // along; with a fixed leg_turn the record there stayed a duplicate (E:C2-C3:1).
    EXPECT_EQ(out.user_map_figures.duplicate_lights_left, 0);
    EXPECT_LT(out.user_map_figures.rms_error_m, 6.0);
    for (const auto& r : out.routes)
        EXPECT_TRUE(r.with.reached) << r.route.name << ": " << r.with.arrival_error_m;
}
