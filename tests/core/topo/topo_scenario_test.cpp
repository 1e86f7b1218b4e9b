// The topological samples driven end to end on RobotRuntime + SimBackend (exploration, kidnapped
// starts, tasks), checked against the world's truth: the "done when" on every sample.

#include "eval/topo_scenario_runner.hpp"
#include "eval/topo_sweep.hpp"
#include "sim/scenario.hpp"

#include <gtest/gtest.h>

namespace waymark {
namespace {

nlohmann::ordered_json run(const std::string& name, bool fuse = true) {
    Scenario s = loadScenario(WAYMARK_SOURCE_DIR "/resources/scenarios/" + name + ".scenario.json");
    s.topo->fuse_lengths = fuse;
    return runTopoScenario(s).report;
}

// `maxFinalError`: how far from the place a task may end (the runner's `reached` allows 1 m).
void expectDone(const nlohmann::ordered_json& r, double maxFinalError = 0.5) {
    const auto& c = r["classification"];
    EXPECT_GT(c["passes"].get<int>(), 0);
    EXPECT_EQ(c["correct"], c["passes"]) << c.dump();
    EXPECT_EQ(c["spurious"], 0);
    EXPECT_EQ(c["door_false_outlets"], 0);
    EXPECT_EQ(c["missed"], 0) << c["missed_at"].dump(); // junctions driven through
    EXPECT_EQ(r["safety"]["contacts"], 0) << r["safety"].dump();
    const auto& m = r["map"];
    EXPECT_TRUE(m["complete"].get<bool>());
    EXPECT_TRUE(m["isomorphic_to_truth"].get<bool>()) << m.dump();
    EXPECT_EQ(m["false_closures"], 0);
    EXPECT_GE(m["loop_closures"].get<int>(), 1);
    for (const auto& l : r["localization"]) {
        EXPECT_TRUE(l["correct"].get<bool>()) << l.dump();
        EXPECT_GE(l["junctions_to_localize"].get<int>(), 1);
    }
    for (const auto& t : r["tasks"]) {
        EXPECT_TRUE(t["reached"].get<bool>()) << t.dump();
        EXPECT_LT(t["final_error_m"].get<double>(), maxFinalError);
        EXPECT_FALSE(t["types_seen"].get<std::string>().empty());
    }
}

TEST(TopoScenario, LoopWithTJunctionsAndDeadEnds) {
    expectDone(run("topo-loop"));
}

TEST(TopoScenario, OpenDoorsAreNoOutlets) {
    const auto r = run("topo-doors");
    expectDone(r);
}

TEST(TopoScenario, SymmetricRingWithLengthFusion) {
    expectDone(run("topo-ring"));
}

// Remark 2: with corridor types alone every junction of the ring looks the same; at this seed
// the loop is closed onto the wrong junction after four consistent observations.
TEST(TopoScenario, ObstaclesInCorridorsAreDrivenAround) {
    const auto r = run("topo-obstacles");
    // A box 1.5 m before a junction's opening leaves the robot off the centre line there and
    // the type to be read by looking round: the task after it ends 0.66 m from its place.
    expectDone(r, 1.0);
    // Five boxes, one in front of an open door, one just past a junction: none is mapped as a
    // dead end and the body never comes within a margin of one.
    EXPECT_GT(r["safety"]["min_obstacle_clearance_m"].get<double>(), 0.35) << r["safety"].dump();
}

TEST(TopoScenario, SymmetricRingFailsWithTheTypesAlone) {
    const auto r = run("topo-ring", false);
    EXPECT_EQ(r["rule"], "types (paper)");
    EXPECT_FALSE(r["map"]["isomorphic_to_truth"].get<bool>());
    EXPECT_GE(r["map"]["false_closures"].get<int>(), 1);
}

TEST(TopoScenario, SweepCountsRunsThatMeetEveryCheck) {
    const Scenario s =
        loadScenario(WAYMARK_SOURCE_DIR "/resources/scenarios/topo-loop.scenario.json");
    TopoSweepGrid grid;
    grid.noise = {0.02};
    grid.seeds = 1;
    grid.rules = {"fused"};
    const auto report = runTopoSweep(s, grid);
    ASSERT_EQ(report["cells"].size(), 1u);
    const auto& c = report["cells"][0];
    EXPECT_EQ(c["noise"], 0.02);
    EXPECT_EQ(c["runs"], 1);
    EXPECT_EQ(c["runs_ok"], 1);
    EXPECT_EQ(c["tasks_reached"], c["tasks"]);
    EXPECT_NE(topoSweepTable(report).find("fused   0.020"), std::string::npos);
    grid.rules = {"greedy"};
    EXPECT_THROW(runTopoSweep(s, grid), std::invalid_argument);
}

} // namespace
} // namespace waymark
