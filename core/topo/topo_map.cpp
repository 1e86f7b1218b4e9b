#include "topo/topo_map.hpp"

#include <limits>

namespace waymark {

std::string turnActionName(TurnAction a) {
    switch (a) {
    case TurnAction::Left:
        return "left";
    case TurnAction::Forward:
        return "forward";
    case TurnAction::Right:
        return "right";
    case TurnAction::Back:
        return "back";
    }
    return "forward";
}

int turnedHeading(int heading, TurnAction a) {
    const int delta[] = {1, 0, 3, 2};
    return (heading + delta[int(a)]) % 4;
}

int TopoMap::addNode(const Eigen::Vector2d& sketch) {
    TopoNode n;
    n.sketch = sketch;
    nodes.push_back(n);
    return int(nodes.size()) - 1;
}

int TopoMap::addStub(int node, int port) {
    TopoBranch b;
    b.ends[0] = {node, port};
    branches.push_back(b);
    const int id = int(branches.size()) - 1;
    nodes[size_t(node)].ports[size_t(port)] = id;
    return id;
}

int TopoMap::arrivalHeading(const TopoState& s) const {
    return (branches[size_t(s.branch)].ends[size_t(s.toward)].port + 2) % 4;
}

CorridorType TopoMap::typeSeen(int node, int heading) const {
    const auto& p = nodes[size_t(node)].ports;
    return corridorType(p[size_t((heading + 1) % 4)] >= 0, p[size_t(heading)] >= 0,
                        p[size_t((heading + 3) % 4)] >= 0);
}

std::optional<TopoState> TopoMap::transition(const TopoState& s, TurnAction a) const {
    const BranchEnd& at = branches[size_t(s.branch)].ends[size_t(s.toward)];
    if (at.open())
        return std::nullopt;
    const int out = turnedHeading(arrivalHeading(s), a);
    const int b = nodes[size_t(at.node)].ports[size_t(out)];
    if (b < 0)
        return std::nullopt;
    const TopoBranch& br = branches[size_t(b)];
    // Leave by the end that is (node, out); drive toward the other one.
    const int from = (br.ends[0].node == at.node && br.ends[0].port == out) ? 0 : 1;
    return TopoState{b, 1 - from};
}

std::vector<TopoState> TopoMap::states() const {
    std::vector<TopoState> out;
    for (size_t b = 0; b < branches.size(); ++b)
        if (branches[b].explored())
            for (int e = 0; e < 2; ++e)
                out.push_back({int(b), e});
    return out;
}

int TopoMap::openStubs() const {
    int n = 0;
    for (size_t b = 0; b < branches.size(); ++b)
        if (inUse(int(b)) && !branches[b].explored())
            ++n;
    return n;
}

bool TopoMap::inUse(int b) const {
    const TopoBranch& br = branches[size_t(b)];
    return !br.ends[0].open() || !br.ends[1].open();
}

int TopoMap::branchCount() const {
    int n = 0;
    for (size_t b = 0; b < branches.size(); ++b)
        n += inUse(int(b)) ? 1 : 0;
    return n;
}

int TopoMap::findNode(const std::string& name) const {
    for (size_t i = 0; i < nodes.size(); ++i)
        if (label(int(i)) == name)
            return int(i);
    return -1;
}

std::string TopoMap::label(int n) const {
    const std::string& name = nodes[size_t(n)].name;
    return name.empty() ? "n" + std::to_string(n + 1) : name;
}

void TopoMap::removeBranch(int b) {
    for (BranchEnd& e : branches[size_t(b)].ends) {
        if (!e.open() && nodes[size_t(e.node)].ports[size_t(e.port)] == b)
            nodes[size_t(e.node)].ports[size_t(e.port)] = -1;
        e = BranchEnd{};
    }
}

std::vector<int> TopoMap::compact() {
    std::vector<int> nodeMap(nodes.size(), -1), branchMap(branches.size(), -1);
    std::vector<TopoNode> keptNodes;
    for (size_t n = 0; n < nodes.size(); ++n) {
        bool reached = false;
        for (int b : nodes[n].ports)
            reached = reached || b >= 0;
        if (reached) {
            nodeMap[n] = int(keptNodes.size());
            keptNodes.push_back(nodes[n]);
        }
    }
    std::vector<TopoBranch> keptBranches;
    for (size_t b = 0; b < branches.size(); ++b)
        if (inUse(int(b))) {
            branchMap[b] = int(keptBranches.size());
            TopoBranch br = branches[b];
            for (BranchEnd& e : br.ends)
                if (!e.open())
                    e.node = nodeMap[size_t(e.node)];
            keptBranches.push_back(br);
        }
    for (TopoNode& n : keptNodes)
        for (int& b : n.ports)
            if (b >= 0)
                b = branchMap[size_t(b)];
    nodes = std::move(keptNodes);
    branches = std::move(keptBranches);
    return nodeMap;
}

} // namespace waymark
