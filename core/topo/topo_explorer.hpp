#pragma once

#include "topo/topo_belief.hpp"
#include "topo/topo_map.hpp"

#include <random>
#include <string>
#include <vector>

namespace waymark {

struct ExplorerParams {
    BeliefModel model;                // what P(o|s) of loop closing uses besides corridor types
    int min_closing_observations = 4; // the paper's k >= 4
    unsigned seed = 1;                // the random exploration policy
};

// One loop closed: the new node that turned out to be `into` and what the belief rested on.
struct LoopClosure {
    int tentative = -1, into = -1;
    int observations = 0;
};

// A loop-closing test under way: the node found at the end of a stub and the belief that it
// is one of the map's states (eq. 10), with the robot's own states at each observation.
struct ClosingTest {
    int node = -1;
    TopoBelief belief;
    std::vector<TopoState> trail;
};

// Autonomous exploration and topological map generation (paper §IV-A, C and Fig. 8): the robot
// reports each junction it reaches (its corridor type and the odometry length of the branch it
// drove) and is told which way to go. A junction at the end of an unexplored stub is added and
// tested against the map; the loop is closed when one state has belief 1 after k >= 4
// observations, and the node stays new when every belief is 0.
class TopoExplorer {
  public:
    explicit TopoExplorer(ExplorerParams params = {});

    // The robot reached a junction of type `type` (not Y2) after `length` m since the last one
    // (NaN when unknown: the first drive began mid-branch); `sketch` is its odometry position.
    // Returns the action to take there.
    TurnAction arrive(CorridorType type, double length, const Eigen::Vector2d& sketch);
    // Whether every branch is explored and no loop-closing test is pending.
    bool complete() const;
    const TopoMap& map() const { return map_; }
    // The robot's state: the branch it drives and which end it drives toward.
    TopoState state() const { return state_; }
    int heading() const { return heading_; }
    // Returns the node the robot reached last (an index into map()).
    int currentNode() const { return atNode_; }
    // Returns how often a known junction was seen as another type.
    int surprises() const { return surprises_; }
    const std::vector<LoopClosure>& closures() const { return closures_; }
    const std::vector<ClosingTest>& tests() const { return tests_; }
    // Returns the map with removed nodes and branches dropped (node labels renumbered).
    TopoMap finishedMap() const;

  private:
    TurnAction chooseAction(int node, CorridorType type);
    // Closes the loop test `test` found; false (and the hypothesis refuted) when merging it
    // would be inconsistent.
    bool close(size_t test, size_t hypothesis);
    void startTest(int node, int arrivalBranch, CorridorType type);

    ExplorerParams params_;
    std::mt19937 rng_;
    TopoMap map_;
    TopoState state_{-1, 1};
    int heading_ = 0;
    int atNode_ = -1;
    int surprises_ = 0; // arrivals where the map's node type differed from the observation
    std::vector<ClosingTest> tests_;
    std::vector<LoopClosure> closures_;
};

} // namespace waymark
