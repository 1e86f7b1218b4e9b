#include "eval/scenario_runner.hpp"
#include "sim/scenario.hpp"

#include <gtest/gtest.h>

using namespace waymark;

namespace {
// The ladder sample: learned, corrected and both its routes driven (with and without light
// corrections), once for the whole binary.
class LadderNavigation : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        scenario_ = new Scenario(
            loadScenario(WAYMARK_SOURCE_DIR "/resources/scenarios/ladder.scenario.json"));
        outcome_ = new ScenarioOutcome(runScenario(*scenario_));
    }
    static void TearDownTestSuite() {
        delete outcome_;
        delete scenario_;
    }
    static Scenario* scenario_;
    static ScenarioOutcome* outcome_;
};
Scenario* LadderNavigation::scenario_ = nullptr;
ScenarioOutcome* LadderNavigation::outcome_ = nullptr;
} // namespace

TEST_F(LadderNavigation, EveryRouteArrivesWithinFifteenCentimetres) {
    ASSERT_EQ(outcome_->routes.size(), 2u);
    for (const auto& r : outcome_->routes) {
        EXPECT_EQ(r.with.end_state, "done") << r.route.name;
        EXPECT_TRUE(r.with.reached) << r.route.name;
        EXPECT_LT(r.with.arrival_error_m, 0.15) << r.route.name;
        EXPECT_LT(r.with.max_waypoint_error_m, 0.3) << r.route.name;
    }
}

TEST_F(LadderNavigation, LightCorrectionsAreWhatMakesItArrive) {
    for (const auto& r : outcome_->routes) {
        // One correction per few lights passed at least, and odometry alone ends metres away.
        EXPECT_GE(r.with.corrections, 8) << r.route.name;
        EXPECT_EQ(r.without.corrections, 0) << r.route.name;
        EXPECT_GT(r.without.arrival_error_m, 5 * r.with.arrival_error_m) << r.route.name;
    }
}

TEST_F(LadderNavigation, JumpIsExecutedWhereTheMapIsOpen) {
    // "G to C" leaves the dead end G-E and continues along E-F: the robot map holds E three
    // times, and the route re-attaches from the dead-end record to the one of the E-F pass.
    const auto& gc = outcome_->routes[0];
    ASSERT_EQ(gc.route.name, "G to C");
    EXPECT_EQ(gc.mission.counts().second, 1);
    const JumpStep* jump = nullptr;
    for (const auto& s : gc.mission.steps)
        if ((jump = std::get_if<JumpStep>(&s)))
            break;
    ASSERT_NE(jump, nullptr);
    const auto* from = outcome_->learning.map.findLight(jump->from_light);
    const auto* to = outcome_->learning.map.findLight(jump->to_light);
    ASSERT_TRUE(from && to);
    EXPECT_EQ(from->truth, std::optional<std::string>("N:E"));
    EXPECT_EQ(to->truth, std::optional<std::string>("N:E"));
    // Had the jump not been executed, the robot would have driven the E-F part in the wrong
    // chart: metres off, not centimetres.
    EXPECT_TRUE(gc.with.reached);
}
