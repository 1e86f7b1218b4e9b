#include "topo/topo_planner.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <cmath>

namespace waymark {

std::optional<TopoDestination> findDestination(const TopoMap& map, const std::string& node,
                                               const std::string& toward, double distance,
                                               std::string& error) {
    const int a = map.findNode(node), b = map.findNode(toward);
    if (a < 0 || b < 0) {
        error = "no node \"" + (a < 0 ? node : toward) + "\" on the map";
        return std::nullopt;
    }
    std::optional<TopoDestination> found;
    for (int p = 0; p < 4; ++p) {
        const int br = map.nodes[size_t(a)].ports[size_t(p)];
        if (br < 0 || !map.branches[size_t(br)].explored())
            continue;
        const TopoBranch& x = map.branches[size_t(br)];
        const int far = (x.ends[0].node == a && x.ends[0].port == p) ? 1 : 0;
        if (x.ends[size_t(far)].node != b)
            continue;
        if (found) {
            error = "two corridors join " + node + " and " + toward + "; the place is ambiguous";
            return std::nullopt;
        }
        if (distance < 0 || (!std::isnan(x.length) && distance > x.length)) {
            error = "distance " + std::to_string(distance) + " m is outside the " +
                    std::to_string(x.length) + " m corridor " + node + "-" + toward;
            return std::nullopt;
        }
        found = TopoDestination{a, p, distance};
    }
    if (!found)
        error = "no corridor joins " + node + " and " + toward;
    return found;
}

std::optional<std::vector<TurnAction>> planRoute(const TopoMap& map, const TopoState& from,
                                                 const TopoDestination& to) {
    using Graph =
        boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                              boost::property<boost::edge_weight_t, double>>;
    constexpr TurnAction kActions[] = {TurnAction::Left, TurnAction::Forward, TurnAction::Right,
                                       TurnAction::Back};
    const auto vertex = [](const TopoState& s) { return size_t(2 * s.branch + s.toward); };
    const size_t n = 2 * map.branches.size();
    Graph g(n);
    for (size_t b = 0; b < map.branches.size(); ++b)
        for (int e = 0; e < 2; ++e) {
            const TopoState s{int(b), e};
            if (!map.branches[b].explored())
                continue;
            for (TurnAction a : kActions)
                if (const auto t = map.transition(s, a)) {
                    const double len = map.branches[size_t(t->branch)].length;
                    // A U-turn costs as much as a short drive, so that it is not taken lightly.
                    const double w =
                        (std::isnan(len) ? 10.0 : len) + (a == TurnAction::Back ? 5 : 0);
                    boost::add_edge(vertex(s), vertex(*t), w, g);
                }
        }
    const int goalBranch = map.nodes[size_t(to.node)].ports[size_t(to.port)];
    if (goalBranch < 0)
        return std::nullopt;
    const TopoBranch& gb = map.branches[size_t(goalBranch)];
    const int goalToward = (gb.ends[0].node == to.node && gb.ends[0].port == to.port) ? 1 : 0;
    const size_t goal = vertex({goalBranch, goalToward});

    std::vector<size_t> pred(n);
    std::vector<double> dist(n);
    boost::dijkstra_shortest_paths(g, vertex(from),
                                   boost::predecessor_map(pred.data()).distance_map(dist.data()));
    if (goal != vertex(from) && pred[goal] == goal)
        return std::nullopt;
    std::vector<size_t> chain{goal};
    while (chain.back() != vertex(from))
        chain.push_back(pred[chain.back()]);
    std::vector<TurnAction> actions;
    for (size_t i = chain.size() - 1; i > 0; --i) {
        const TopoState s{int(chain[i] / 2), int(chain[i] % 2)};
        const size_t next = chain[i - 1];
        for (TurnAction a : kActions)
            if (const auto t = map.transition(s, a); t && vertex(*t) == next) {
                actions.push_back(a);
                break;
            }
    }
    return actions;
}

} // namespace waymark
