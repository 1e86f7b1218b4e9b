#include "truth_walker.hpp"

#include "topo/topo_belief.hpp"
#include "topo/topo_explorer.hpp"

#include <gtest/gtest.h>

#include <random>

namespace waymark {
namespace {

using test::gridWorld;
using test::TruthWalker;

// A 20 x 10 loop with a T-junction stub to a dead end on its north side:
//   D (dead end)
//   |
//   C ---- B
//   |      |
//   E ---- A
World loopWithDeadEnd() {
    return gridWorld({{"A", {20, 0}},
                      {"B", {20, 10}},
                      {"C", {0, 10}},
                      {"D", {0, 16}},
                      {"E", {0, 0}},
                      {"M", {10, 0}}},
                     {{"A", "B"}, {"B", "C"}, {"C", "D"}, {"C", "E"}, {"E", "M"}, {"M", "A"}});
}

// Explores with a perfect walker from a state until complete or `maxArrivals`.
// Each drive's length is off by `drift` (a share, seeded normal).
TopoExplorer explore(const World& world, ExplorerParams params, TopoState start,
                     int maxArrivals = 200, double drift = 0.0) {
    TruthWalker walker{corridorTopology(world).asMap(), start};
    TopoExplorer explorer(params);
    std::mt19937 rng(params.seed);
    std::normal_distribution<double> error(0.0, drift);
    bool first = true;
    for (int i = 0; i < maxArrivals && !explorer.complete(); ++i) {
        auto [type, length] = walker.arrive(1.0 + error(rng));
        if (first)
            length = std::numeric_limits<double>::quiet_NaN(); // began mid-branch
        first = false;
        const TurnAction a = explorer.arrive(type, length, Eigen::Vector2d::Zero());
        EXPECT_TRUE(walker.act(a)) << "the explorer chose a way that does not exist";
    }
    return explorer;
}

TEST(CorridorTopology, StraightNodesAreNoNodes) {
    const TruthTopology t = corridorTopology(loopWithDeadEnd());
    // M lies on the straight corridor E-A: not a node; its branch E-A is 20 m.
    EXPECT_EQ(t.find("M"), -1);
    EXPECT_EQ(t.nodes.size(), 5u);
    EXPECT_EQ(t.branches.size(), 5u);
    const TopoMap m = t.asMap();
    // Arriving at C from E (heading north): left is no corridor... C has B east, D north, E south.
    EXPECT_EQ(m.typeSeen(t.find("C"), 1), corridorType(false, true, true));  // Y3
    EXPECT_EQ(m.typeSeen(t.find("D"), 1), 0);                                // dead end
    EXPECT_EQ(m.typeSeen(t.find("A"), 0), corridorType(true, false, false)); // Y4 left turn
}

TEST(TopoBelief, EqualPriorsAndConflictingObservationGivesZero) {
    const TopoMap m = corridorTopology(loopWithDeadEnd()).asMap();
    TopoBelief belief(BeliefModel{false});
    belief.reset(m.states());
    ASSERT_EQ(belief.hypotheses().size(), 10u); // 2n states, n = 5 branches (eq. 8)
    for (double b : belief.beliefs())
        EXPECT_DOUBLE_EQ(b, 0.1);
    // A dead end is seen from one state only: arriving at D from C. Bel = 1 there (eq. 12).
    belief.observe(m, 0, std::numeric_limits<double>::quiet_NaN());
    const auto bel = belief.beliefs();
    int ones = 0;
    for (size_t i = 0; i < bel.size(); ++i) {
        if (bel[i] == 1.0) {
            ++ones;
            EXPECT_EQ(m.headNode(belief.hypotheses()[i].now), 3); // D
        } else {
            EXPECT_EQ(bel[i], 0.0);
        }
    }
    EXPECT_EQ(ones, 1);
    // A crossroad is seen nowhere: every belief is 0.
    TopoBelief none(BeliefModel{false});
    none.reset(m.states());
    none.observe(m, 7, std::numeric_limits<double>::quiet_NaN());
    EXPECT_TRUE(none.allZero());
}

TEST(TopoBelief, LeftTurnsNeedThreeJunctionsWithTypesAlone) {
    const TruthTopology t = corridorTopology(loopWithDeadEnd());
    const TopoMap m = t.asMap();
    TopoBelief belief(BeliefModel{false});
    belief.reset(m.states());
    const double unknown = std::numeric_limits<double>::quiet_NaN();
    // Y4 (a left turn only) is seen from three states, worked by hand: at A heading east (from
    // E; left is B), at B heading north (from A; left is C), at E heading south (from C; left
    // is A). Eq. 12 gives each 1/3.
    belief.observe(m, 4, unknown);
    int thirds = 0;
    for (double b : belief.beliefs())
        thirds += std::abs(b - 1.0 / 3.0) < 1e-12 ? 1 : 0;
    EXPECT_EQ(thirds, 3);
    EXPECT_FALSE(belief.decided(1));
    // Left again: A->B sees Y4, B->C sees Y5 (left E, right D), E->A sees Y4. Two remain.
    belief.act(m, TurnAction::Left);
    belief.observe(m, 4, unknown);
    int halves = 0;
    for (double b : belief.beliefs())
        halves += b == 0.5 ? 1 : 0;
    EXPECT_EQ(halves, 2);
    EXPECT_FALSE(belief.decided(2));
    // Left once more: B->C sees Y5, A->B sees Y4. Seeing Y5 leaves the start at A from E.
    belief.act(m, TurnAction::Left);
    belief.observe(m, 5, unknown);
    const auto decided = belief.decided(3);
    ASSERT_TRUE(decided);
    EXPECT_EQ(m.headNode(belief.hypotheses()[*decided].start), t.find("A"));
    EXPECT_EQ(m.headNode(belief.hypotheses()[*decided].now), t.find("C"));
}

TEST(TopoBelief, LengthFusionRulesOutABranchOfTheWrongLength) {
    const TruthTopology t = corridorTopology(loopWithDeadEnd());
    const TopoMap m = t.asMap();
    TopoBelief belief(BeliefModel{true, 0.5, 0.05});
    belief.reset(m.states());
    // Y4 after 20.3 m: only A-from-E has a 20 m branch (E-A); A-B and C-E are 10 m.
    belief.observe(m, 4, 20.3);
    const auto decided = belief.decided(1);
    ASSERT_TRUE(decided);
    EXPECT_EQ(m.headNode(belief.hypotheses()[*decided].now), t.find("A"));
    // Within the tolerance the likelihood is the Gaussian of the difference: sd = 0.5 + 1.0.
    EXPECT_NEAR(belief.hypotheses()[*decided].weight, std::exp(-0.5 * (0.3 / 1.5) * (0.3 / 1.5)),
                1e-12);
    // Without the length all three stay.
    TopoBelief types(BeliefModel{false});
    types.reset(m.states());
    types.observe(m, 4, 20.3);
    EXPECT_FALSE(types.decided(1));
}

TEST(TopoExplorer, ClosesTheLoopAndFindsTheDeadEnd) {
    const World world = loopWithDeadEnd();
    const TruthTopology truth = corridorTopology(world);
    for (unsigned seed = 1; seed <= 20; ++seed) {
        ExplorerParams params;
        params.seed = seed;
        // Start on E-A heading east.
        const TopoExplorer e =
            explore(world, params, {truth.nodes[size_t(truth.find("E"))].ports[0], 1});
        ASSERT_TRUE(e.complete()) << "seed " << seed;
        const TopoMap learned = e.finishedMap();
        EXPECT_TRUE(isomorphicMaps(learned, truth.asMap())) << "seed " << seed;
        EXPECT_GE(e.closures().size(), 1u) << "seed " << seed;
    }
}

TEST(TopoExplorer, LoopClosingWaitsForFourObservations) {
    const World world = loopWithDeadEnd();
    const TruthTopology truth = corridorTopology(world);
    ExplorerParams params;
    params.seed = 3;
    const TopoExplorer e =
        explore(world, params, {truth.nodes[size_t(truth.find("E"))].ports[0], 1});
    for (const LoopClosure& c : e.closures())
        EXPECT_GE(c.observations, 4);
}

// A ring of four T-junctions whose outlets all point outward to dead ends: every junction
// looks alike (Remark 2). The sides differ in length: 24 m and 12 m.
World symmetricRing() {
    return gridWorld({{"A", {0, 0}},
                      {"B", {24, 0}},
                      {"C", {24, 12}},
                      {"D", {0, 12}},
                      {"a", {0, -6}},
                      {"b", {30, 0}},
                      {"c", {24, 18}},
                      {"d", {-6, 12}}},
                     {{"A", "B"},
                      {"B", "C"},
                      {"C", "D"},
                      {"D", "A"},
                      {"A", "a"},
                      {"B", "b"},
                      {"C", "c"},
                      {"D", "d"}});
}

TEST(TopoExplorer, SymmetricRingNeedsLengths) {
    const World world = symmetricRing();
    const TruthTopology truth = corridorTopology(world);
    int fusedOk = 0, paperOk = 0;
    for (unsigned seed = 1; seed <= 10; ++seed) {
        for (bool fuse : {true, false}) {
            ExplorerParams params;
            params.seed = seed;
            params.model.fuse = fuse;
            params.model.heading = fuse;
            const TopoExplorer e = explore(
                world, params, {truth.nodes[size_t(truth.find("A"))].ports[0], 1}, 120, 0.02);
            const bool ok = e.complete() && isomorphicMaps(e.finishedMap(), truth.asMap());
            (fuse ? fusedOk : paperOk) += ok ? 1 : 0;
        }
    }
    EXPECT_EQ(fusedOk, 10);
    // Types alone cannot tell the junctions apart: seeds 1 and 2 close the loop onto the
    // first junction after four consistent observations and stop with a 2-node map.
    EXPECT_EQ(paperOk, 8);
}

} // namespace
} // namespace waymark
