#pragma once

#include "topo/corridor_types.hpp"

#include <Eigen/Core>

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace waymark {

// What the robot does at a junction, relative to its heading.
enum class TurnAction { Left, Forward, Right, Back };

// Returns "left", "forward", "right", "back".
std::string turnActionName(TurnAction a);

// Returns whether a junction of `type` has a way out for `a` (a U-turn is always possible).
inline bool typeAllows(CorridorType type, TurnAction a) {
    switch (a) {
    case TurnAction::Left:
        return (type & 4) != 0;
    case TurnAction::Forward:
        return (type & 2) != 0;
    case TurnAction::Right:
        return (type & 1) != 0;
    case TurnAction::Back:
        return true;
    }
    return false;
}

// Directions are quarter turns counter-clockwise in the map's frame (0..3). Returns the
// heading after `a` from `heading`.
int turnedHeading(int heading, TurnAction a);

// One end of a branch: the node and the direction (port) the branch leaves it by; node -1 is
// an end nobody has reached yet (an unexplored stub).
struct BranchEnd {
    int node = -1;
    int port = -1;
    bool open() const { return node < 0; }
};

// A corridor between two junctions (paper §IV-A). `length` is the mean of the odometry
// lengths measured over `traversals` complete drives; NaN before the first.
struct TopoBranch {
    std::array<BranchEnd, 2> ends;
    double length = std::numeric_limits<double>::quiet_NaN();
    int traversals = 0;
    bool explored() const { return !ends[0].open() && !ends[1].open(); }
};

// A junction: the branch on each of its four directions (-1: wall), an operator's name and a
// sketch position from odometry (for drawing only).
struct TopoNode {
    std::array<int, 4> ports{-1, -1, -1, -1};
    std::string name;
    Eigen::Vector2d sketch = Eigen::Vector2d::Zero();
};

// Where a robot is on the map: on `branch`, driving toward its end `toward` (0 or 1): the
// paper's s_ij = (b_i, n_j) of eq. 8.
struct TopoState {
    int branch = -1;
    int toward = 1;
    bool operator==(const TopoState& o) const = default;
};

// The topological map: nodes (junctions, corners, dead ends; a straight corridor is no node)
// and branches; a branch with an open end is an unexplored stub.
class TopoMap {
  public:
    std::vector<TopoNode> nodes;
    std::vector<TopoBranch> branches; // removed branches keep their index with both ends open
                                      // and no node referring to them (see compact())

    // Adds a node at `sketch` and returns its index.
    int addNode(const Eigen::Vector2d& sketch);
    // Adds a branch leaving `node` by `port` with an open far end; returns its index.
    int addStub(int node, int port);
    // Returns the node state `s` drives toward.
    int headNode(const TopoState& s) const { return branches[s.branch].ends[s.toward].node; }
    // Returns the heading (map frame) of a robot arriving in state `s`.
    int arrivalHeading(const TopoState& s) const;
    // Returns the corridor type seen arriving at `node` with `heading` (paper Fig. 2).
    CorridorType typeSeen(int node, int heading) const;
    // The paper's transition T(s, a) (Fig. 6): the state after action `a` at the node `s`
    // drives toward; nothing when there is no corridor that way or it leads into a stub's open
    // end from the wrong side.
    std::optional<TopoState> transition(const TopoState& s, TurnAction a) const;
    // Returns every state (both directions of every explored branch), the paper's 2n states.
    std::vector<TopoState> states() const;
    // Returns the number of open stubs.
    int openStubs() const;
    // Returns the number of branches in use (not removed).
    int branchCount() const;
    // Returns whether branch `b` is in use.
    bool inUse(int b) const;
    // Returns the node named `name` (or "n<index>"), -1 when none.
    int findNode(const std::string& name) const;
    // Returns the label of node `n`: its name, or "n<index>".
    std::string label(int n) const;
    // Removes branch `b` from its nodes' ports and marks it unused.
    void removeBranch(int b);
    // Drops unused branches and nodes no branch reaches, renumbering; returns old->new node.
    std::vector<int> compact();
};

} // namespace waymark
