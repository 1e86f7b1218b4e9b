#pragma once

// A robot that walks a world's true topological graph exactly: what the explorer would be told
// by a perfect classifier and perfect odometry (tests only).

#include "sim/corridor_topology.hpp"

#include <cmath>

namespace waymark::test {

struct TruthWalker {
    TopoMap truth;
    TopoState state;
    double noise = 0.0; // relative length error of each drive

    // Arrives at the node ahead: its type and the branch length driven.
    std::pair<CorridorType, double> arrive(double scale = 1.0) const {
        const int node = truth.headNode(state);
        return {truth.typeSeen(node, truth.arrivalHeading(state)),
                truth.branches[size_t(state.branch)].length * scale};
    }
    // Takes action `a` at the node ahead; false when there is no corridor that way.
    bool act(TurnAction a) {
        const auto next = truth.transition(state, a);
        if (!next)
            return false;
        state = *next;
        return true;
    }
};

// Builds a world from nodes and edges (corridor 2.4 m wide).
inline World gridWorld(const std::vector<std::pair<std::string, Eigen::Vector2d>>& nodes,
                       const std::vector<std::pair<std::string, std::string>>& edges) {
    World w;
    w.name = "test";
    for (const auto& [n, p] : nodes) {
        w.nodes[n] = p;
        w.node_order.push_back(n);
    }
    for (const auto& [a, b] : edges)
        w.edges.push_back({a, b});
    return w;
}

} // namespace waymark::test
