#pragma once

#include "topo/topo_map.hpp"

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// A place on the map: on the branch leaving `node` by `port`, `distance` m from the node.
struct TopoDestination {
    int node = -1;
    int port = -1;
    double distance = 0.0;
};

// Finds the destination `distance` m from the node labelled `node` along the branch to the
// node labelled `toward`. Nothing, with `error` saying why, when there is none, when two
// branches join them (ambiguous) or when the distance is outside the branch.
std::optional<TopoDestination> findDestination(const TopoMap& map, const std::string& node,
                                               const std::string& toward, double distance,
                                               std::string& error);

// Plans the shortest way (Dijkstra over the states of eq. 8 with Boost.Graph, weighted by
// branch length) from arriving in state `from` to leaving onto the destination's branch: the
// action to take at each junction from headNode(from) on. Nothing when it cannot be reached.
std::optional<std::vector<TurnAction>> planRoute(const TopoMap& map, const TopoState& from,
                                                 const TopoDestination& to);

} // namespace waymark
