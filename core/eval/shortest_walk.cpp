#include "eval/shortest_walk.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <limits>
#include <vector>

namespace waymark {

std::optional<double> shortestWalk(const PlacementSite& site, const Eigen::Vector2d& from,
                                   const Eigen::Vector2d& to, double reach) {
    if (!crossesWall(site.walls, from, to))
        return (to - from).norm();
    using Graph =
        boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                              boost::property<boost::edge_weight_t, double>>;
    // Vertices: the places, then `from`, then `to`.
    std::vector<Eigen::Vector2d> at = site.places;
    at.push_back(from);
    at.push_back(to);
    const size_t n = at.size();
    Graph g(n);
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j) {
            const double d = (at[i] - at[j]).norm();
            if (d <= reach && !crossesWall(site.walls, at[i], at[j]))
                boost::add_edge(i, j, d, g);
        }
    std::vector<double> dist(n);
    boost::dijkstra_shortest_paths(g, n - 2,
                                   boost::distance_map(boost::make_iterator_property_map(
                                       dist.begin(), boost::get(boost::vertex_index, g))));
    // Dijkstra leaves an unreached vertex at the largest double, not at infinity.
    if (!(dist[n - 1] < std::numeric_limits<double>::max()))
        return std::nullopt;
    return dist[n - 1];
}

} // namespace waymark
