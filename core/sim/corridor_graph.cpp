#include "sim/corridor_graph.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace waymark {
namespace {

using Graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                          boost::property<boost::edge_weight_t, double>>;

struct IndexedGraph {
    Graph graph;
    std::vector<std::string> names;
    std::map<std::string, int> index;
};

IndexedGraph buildGraph(const World& world) {
    IndexedGraph g;
    for (const auto& [name, pos] : world.nodes) {
        g.index[name] = static_cast<int>(g.names.size());
        g.names.push_back(name);
    }
    g.graph = Graph(g.names.size());
    for (const auto& e : world.edges) {
        const double len = (world.nodes.at(e.from) - world.nodes.at(e.to)).norm();
        boost::add_edge(g.index.at(e.from), g.index.at(e.to), len, g.graph);
    }
    return g;
}

} // namespace

std::vector<std::string> shortestCorridorPath(const World& world, const std::string& from,
                                              const std::string& to) {
    if (!world.nodes.count(from) || !world.nodes.count(to))
        return {};
    if (from == to)
        return {from};
    const IndexedGraph g = buildGraph(world);
    const auto n = boost::num_vertices(g.graph);
    std::vector<Graph::vertex_descriptor> pred(n);
    std::vector<double> dist(n);
    const auto src = static_cast<Graph::vertex_descriptor>(g.index.at(from));
    boost::dijkstra_shortest_paths(g.graph, src,
                                   boost::predecessor_map(pred.data()).distance_map(dist.data()));
    auto v = static_cast<Graph::vertex_descriptor>(g.index.at(to));
    if (pred[v] == v)
        return {};
    std::vector<std::string> path;
    for (; v != src; v = pred[v])
        path.push_back(g.names[v]);
    path.push_back(from);
    std::reverse(path.begin(), path.end());
    return path;
}

std::vector<std::string> expandWalk(const World& world, const std::vector<std::string>& stops) {
    std::vector<std::string> walk;
    for (size_t i = 0; i < stops.size(); ++i) {
        if (i == 0) {
            walk.push_back(stops[0]);
            continue;
        }
        const auto leg = shortestCorridorPath(world, stops[i - 1], stops[i]);
        if (leg.empty())
            throw std::invalid_argument("no corridor joins \"" + stops[i - 1] + "\" and \"" +
                                        stops[i] + "\"");
        walk.insert(walk.end(), leg.begin() + 1, leg.end());
    }
    return walk;
}

double edgeLength(const World& world, const std::string& a, const std::string& b) {
    for (const auto& e : world.edges)
        if ((e.from == a && e.to == b) || (e.from == b && e.to == a))
            return (world.nodes.at(a) - world.nodes.at(b)).norm();
    return -1.0;
}

std::set<std::string> crossingNodes(const World& world, const std::vector<std::string>& walk) {
    std::map<std::string, int> visits;
    for (const auto& n : walk)
        ++visits[n];
    std::set<std::string> out;
    for (const auto& [node, count] : visits)
        if (count > 1 || world.neighbours(node).size() >= 3)
            out.insert(node);
    return out;
}

} // namespace waymark
