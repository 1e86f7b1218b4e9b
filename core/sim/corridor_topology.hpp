#pragma once

#include "sim/world.hpp"
#include "topo/topo_map.hpp"

#include <string>
#include <vector>

namespace waymark {

// The true topological graph of a world (ground truth, for evaluation and tests): junctions,
// corners and dead ends are nodes; a node of degree 2 whose corridor goes straight on is none.
// Ports are the four axis directions of the world frame (0 = +x, counter-clockwise).
struct TruthTopology {
    struct Node {
        std::string name;                         // the world node
        std::array<int, 4> ports{-1, -1, -1, -1}; // branch per direction
    };
    struct Branch {
        std::array<BranchEnd, 2> ends;
        double length = 0.0;
        std::vector<std::string> path; // world nodes from ends[0] to ends[1]
    };
    std::vector<Node> nodes;
    std::vector<Branch> branches;

    // Returns the node of world node `name`, -1 when it is no topological node.
    int find(const std::string& name) const;
    // Returns the topological map this graph is (names kept), for comparing with a learned one.
    TopoMap asMap() const;
};

// Builds the truth graph. Throws InputError when a corridor is not within 10 degrees of an
// axis (the corridor types of the paper are right-angled).
TruthTopology corridorTopology(const World& world);

// Returns the direction (0..3) of the world vector d, quantised to the nearest axis.
int axisDirection(const Eigen::Vector2d& d);

// Returns whether two maps are the same graph with the same ports up to one rotation of the
// directions, and fills `mapping` (a's node -> b's node) when they are: of several mappings (a
// symmetric building) the one whose branch lengths differ least. Names are ignored.
bool isomorphicMaps(const TopoMap& a, const TopoMap& b, std::vector<int>* mapping = nullptr);

} // namespace waymark
