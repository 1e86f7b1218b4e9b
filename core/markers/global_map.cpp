#include "markers/global_map.hpp"

#include "geometry/rigid_fit.hpp"
#include "markers/map_adjustment.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/graph/kruskal_min_spanning_tree.hpp>

#include <algorithm>
#include <deque>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

namespace waymark {
namespace {

const MappedCode* findCode(const LocalMap& m, const std::string& label) {
    for (const auto& c : m.codes)
        if (c.label == label)
            return &c;
    return nullptr;
}

using Graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                          boost::property<boost::edge_weight_t, double>>;

} // namespace

std::optional<SharedCode> closestSharedCode(const LocalMap& a, const LocalMap& b) {
    std::optional<SharedCode> best;
    for (const auto& ca : a.codes) {
        const MappedCode* cb = findCode(b, ca.label);
        if (!cb)
            continue;
        const double sum = ca.pose.t.norm() + cb->pose.t.norm();
        if (!best || sum < best->distance_sum_m)
            best = SharedCode{ca.label, sum};
    }
    return best;
}

Pose2 joinThroughCode(const LocalMap& a, const LocalMap& b, const std::string& label) {
    const MappedCode* ca = findCode(a, label);
    const MappedCode* cb = findCode(b, label);
    if (!ca || !cb)
        throw std::invalid_argument("code \"" + label + "\" is not in both local maps");
    // a_from_b = a_from_code * (b_from_code)^-1.
    return ca->pose * cb->pose.inverse();
}

std::optional<Pose2> joinThroughCodePositions(const LocalMap& a, const LocalMap& b,
                                              double min_spread_m) {
    std::vector<Eigen::Vector2d> pa, pb;
    for (const auto& ca : a.codes)
        if (const MappedCode* cb = findCode(b, ca.label)) {
            pa.push_back(ca.pose.t);
            pb.push_back(cb->pose.t);
        }
    return rigidFit(pb, pa, min_spread_m);
}

std::vector<GlobalMap> assembleGlobalMaps(const std::vector<LocalMap>& local_maps,
                                          GlobalMapMethod method) {
    const size_t n = local_maps.size();
    std::set<std::string> names;
    for (const auto& m : local_maps)
        if (!names.insert(m.observation_point).second)
            throw std::invalid_argument("two local maps are named \"" + m.observation_point + "\"");

    Graph graph(n);
    std::vector<std::vector<std::optional<SharedCode>>> shared(
        n, std::vector<std::optional<SharedCode>>(n));
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j) {
            shared[i][j] = shared[j][i] = closestSharedCode(local_maps[i], local_maps[j]);
            if (shared[i][j])
                boost::add_edge(i, j, shared[i][j]->distance_sum_m, graph);
        }
    // Dead-reckoned joins (walked_pose), only where no code is shared: their weight puts them
    // after every code join, so the tree takes one only to reach a group codes cannot.
    std::map<std::string, size_t> index;
    for (size_t i = 0; i < n; ++i)
        index[local_maps[i].observation_point] = i;
    const auto walkedParent = [&](size_t v) -> std::optional<size_t> {
        const LocalMap& m = local_maps[v];
        if (!m.walked_pose)
            return std::nullopt;
        const auto u = index.find(m.walked_from);
        if (u == index.end() || u->second == v)
            return std::nullopt;
        return u->second;
    };
    constexpr double kWalkedJoinWeight = 1e6;
    for (size_t v = 0; v < n; ++v)
        if (const auto u = walkedParent(v); u && !shared[*u][v])
            boost::add_edge(*u, v, kWalkedJoinWeight, graph);
    std::vector<int> component(n);
    const int count = n ? boost::connected_components(graph, component.data()) : 0;

    std::vector<Graph::edge_descriptor> tree_edges;
    boost::kruskal_minimum_spanning_tree(graph, std::back_inserter(tree_edges));
    std::vector<std::vector<size_t>> tree(n);
    for (const auto& e : tree_edges) {
        const size_t u = boost::source(e, graph), v = boost::target(e, graph);
        tree[u].push_back(v);
        tree[v].push_back(u);
    }

    // Components are numbered in order of their lowest vertex, so global map k is rooted at
    // the first local map of group k.
    std::vector<GlobalMap> out(static_cast<size_t>(count));
    std::vector<std::optional<Pose2>> placed(n);
    for (int k = 0; k < count; ++k) {
        GlobalMap& g = out[size_t(k)];
        g.id = k;
        size_t root = 0;
        while (component[root] != k)
            ++root;
        std::vector<size_t> order; // BFS over the spanning tree: parents placed first
        std::deque<size_t> queue{root};
        placed[root] = Pose2();
        while (!queue.empty()) {
            const size_t u = queue.front();
            queue.pop_front();
            order.push_back(u);
            std::vector<size_t> next = tree[u];
            std::sort(next.begin(), next.end());
            for (size_t v : next) {
                if (placed[v])
                    continue;
                if (shared[u][v]) {
                    const std::string& label = shared[u][v]->label;
                    // The paper's join through one code; the adjustment starts from the
                    // codes' positions where they hold the angle.
                    const auto byPositions =
                        method == GlobalMapMethod::LeastSquares
                            ? joinThroughCodePositions(local_maps[u], local_maps[v], 0.5)
                            : std::nullopt;
                    placed[v] =
                        *placed[u] *
                        byPositions.value_or(joinThroughCode(local_maps[u], local_maps[v], label));
                    g.joins.push_back(
                        {local_maps[u].observation_point, local_maps[v].observation_point, label});
                } else {
                    placed[v] = walkedParent(v) == u
                                    ? *placed[u] * *local_maps[v].walked_pose
                                    : *placed[u] * local_maps[u].walked_pose->inverse();
                    g.joins.push_back({local_maps[u].observation_point,
                                       local_maps[v].observation_point, "", true});
                }
                queue.push_back(v);
            }
        }
        std::sort(order.begin(), order.end());
        std::map<std::string, double> nearest;
        for (size_t u : order) {
            const LocalMap& m = local_maps[u];
            const Pose2& at = *placed[u];
            g.observation_points[m.observation_point] = at;
            for (const auto& c : m.codes) {
                const double d = c.pose.t.norm();
                auto it = nearest.find(c.label);
                if (it != nearest.end() && it->second <= d)
                    continue;
                nearest[c.label] = d;
                MappedCode mc = c;
                mc.pose = at * c.pose;
                g.codes[c.label] = mc;
            }
            for (const auto& a : m.annotations)
                g.annotations.push_back({a.text, at * a.position});
            for (size_t v : order)
                if (v > u && shared[u][v])
                    g.links.emplace_back(m.observation_point, local_maps[v].observation_point);
        }
        for (size_t u : order)
            if (const std::string& from = local_maps[u].walked_from;
                !from.empty() && g.observation_points.count(from))
                g.passages.emplace_back(from, local_maps[u].observation_point);
        if (method == GlobalMapMethod::LeastSquares && adjustGlobalMap(g, local_maps) > 0.0) {
            g.annotations.clear(); // they move with their adjusted points
            for (size_t u : order)
                for (const auto& a : local_maps[u].annotations)
                    g.annotations.push_back(
                        {a.text,
                         g.observation_points.at(local_maps[u].observation_point) * a.position});
        }
    }
    return out;
}

} // namespace waymark
