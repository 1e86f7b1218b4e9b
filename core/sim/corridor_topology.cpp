#include "sim/corridor_topology.hpp"

#include "base/input_error.hpp"

#include <cmath>
#include <deque>
#include <limits>

namespace waymark {

int axisDirection(const Eigen::Vector2d& d) {
    const double a = std::atan2(d.y(), d.x());
    return int(std::lround(a / (M_PI / 2)) + 4) % 4;
}

int TruthTopology::find(const std::string& name) const {
    for (size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].name == name)
            return int(i);
    return -1;
}

TopoMap TruthTopology::asMap() const {
    TopoMap m;
    for (const Node& n : nodes) {
        TopoNode t;
        t.ports = n.ports;
        t.name = n.name;
        m.nodes.push_back(t);
    }
    for (const Branch& b : branches) {
        TopoBranch t;
        t.ends = b.ends;
        t.length = b.length;
        t.traversals = 1;
        m.branches.push_back(t);
    }
    return m;
}

TruthTopology corridorTopology(const World& world) {
    // Each world node's corridors by direction.
    std::map<std::string, std::array<std::string, 4>> dirs;
    for (const std::string& n : world.node_order)
        dirs[n] = {};
    for (const CorridorEdge& e : world.edges) {
        const Eigen::Vector2d d = world.nodes.at(e.to) - world.nodes.at(e.from);
        const double a = std::atan2(d.y(), d.x());
        const double off = std::abs(std::remainder(a, M_PI / 2));
        if (off > 10.0 * M_PI / 180.0)
            throw InputError(world.name, "/corridors/edges",
                             "corridor " + e.from + "-" + e.to +
                                 " is not along an axis (corridor types need right angles)");
        const int k = axisDirection(d);
        for (const auto& [node, dir, other] :
             {std::tuple{e.from, k, e.to}, std::tuple{e.to, (k + 2) % 4, e.from}}) {
            if (!dirs[node][size_t(dir)].empty())
                throw InputError(world.name, "/corridors/edges",
                                 "node " + node + " has two corridors in one direction");
            dirs[node][size_t(dir)] = other;
        }
    }
    TruthTopology t;
    std::map<std::string, int> index;
    for (const std::string& n : world.node_order) {
        const auto& d = dirs[n];
        int degree = 0;
        for (const auto& s : d)
            degree += s.empty() ? 0 : 1;
        const bool straight =
            degree == 2 && ((!d[0].empty() && !d[2].empty()) || (!d[1].empty() && !d[3].empty()));
        if (degree == 0 || straight)
            continue;
        index[n] = int(t.nodes.size());
        t.nodes.push_back({n, {-1, -1, -1, -1}});
    }
    for (size_t i = 0; i < t.nodes.size(); ++i)
        for (int p = 0; p < 4; ++p) {
            if (t.nodes[i].ports[size_t(p)] >= 0 || dirs[t.nodes[i].name][size_t(p)].empty())
                continue;
            // Walk straight on through corridor nodes that are no junctions.
            TruthTopology::Branch b;
            b.path = {t.nodes[i].name};
            std::string at = t.nodes[i].name;
            int dir = p;
            while (true) {
                const std::string next = dirs[at][size_t(dir)];
                b.length += (world.nodes.at(next) - world.nodes.at(at)).norm();
                b.path.push_back(next);
                at = next;
                if (index.count(at))
                    break;
            }
            const int j = index[at];
            b.ends[0] = {int(i), p};
            b.ends[1] = {j, (dir + 2) % 4};
            const int id = int(t.branches.size());
            t.branches.push_back(b);
            t.nodes[i].ports[size_t(p)] = id;
            t.nodes[size_t(j)].ports[size_t((dir + 2) % 4)] = id;
        }
    return t;
}

namespace {

// Tries mapping a's node `a0` to b's node `b0` with rotation `r`, following ports.
bool tryMapping(const TopoMap& a, const TopoMap& b, int a0, int b0, int r, std::vector<int>& map,
                double& cost) {
    cost = 0.0;
    map.assign(a.nodes.size(), -1);
    std::vector<int> back(b.nodes.size(), -1);
    std::deque<int> queue{a0};
    map[size_t(a0)] = b0;
    back[size_t(b0)] = a0;
    while (!queue.empty()) {
        const int x = queue.front();
        queue.pop_front();
        const int y = map[size_t(x)];
        for (int d = 0; d < 4; ++d) {
            const int ba = a.nodes[size_t(x)].ports[size_t(d)];
            const int bb = b.nodes[size_t(y)].ports[size_t((d + r) % 4)];
            if ((ba < 0) != (bb < 0))
                return false;
            if (ba < 0)
                continue;
            const TopoBranch& ea = a.branches[size_t(ba)];
            const TopoBranch& eb = b.branches[size_t(bb)];
            if (!ea.explored() || !eb.explored())
                return false;
            const int ia = (ea.ends[0].node == x && ea.ends[0].port == d) ? 1 : 0;
            const int ib = (eb.ends[0].node == y && eb.ends[0].port == (d + r) % 4) ? 1 : 0;
            const BranchEnd fa = ea.ends[size_t(ia)], fb = eb.ends[size_t(ib)];
            if (std::isfinite(ea.length) && std::isfinite(eb.length))
                cost += std::abs(ea.length - eb.length); // each branch twice: fine for ranking
            if ((fa.port + r) % 4 != fb.port)
                return false;
            if (map[size_t(fa.node)] < 0 && back[size_t(fb.node)] < 0) {
                map[size_t(fa.node)] = fb.node;
                back[size_t(fb.node)] = fa.node;
                queue.push_back(fa.node);
            } else if (map[size_t(fa.node)] != fb.node) {
                return false;
            }
        }
    }
    for (int m : map)
        if (m < 0)
            return false;
    return true;
}

} // namespace

bool isomorphicMaps(const TopoMap& a, const TopoMap& b, std::vector<int>* mapping) {
    if (a.nodes.size() != b.nodes.size() || a.branchCount() != b.branchCount())
        return false;
    if (a.nodes.empty())
        return true;
    // A symmetric building has several mappings: keep the one whose branch lengths agree best.
    std::vector<int> map, best;
    double bestCost = std::numeric_limits<double>::infinity(), cost = 0.0;
    for (size_t j = 0; j < b.nodes.size(); ++j)
        for (int r = 0; r < 4; ++r)
            if (tryMapping(a, b, 0, int(j), r, map, cost) && cost < bestCost) {
                best = map;
                bestCost = cost;
            }
    if (best.empty())
        return false;
    if (mapping)
        *mapping = best;
    return true;
}

} // namespace waymark
