#include "route/geojson_export.hpp"

#include "route/instance_graph.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <set>

namespace waymark {
namespace {
double q(double v) {
    return std::round(v * 1e4) / 1e4;
}
} // namespace

nlohmann::ordered_json exportGeoJson(const RobotMap& robot, const UserMap& user,
                                     const std::vector<Route>& routes) {
    const InstanceGraph graph(robot, user);
    nlohmann::ordered_json features = nlohmann::ordered_json::array();
    std::map<std::string, int> nodeId;
    for (const auto& l : user.lights) {
        const int id = static_cast<int>(nodeId.size());
        nodeId[l.id] = id;
        features.push_back(
            {{"type", "Feature"},
             {"geometry", {{"type", "Point"}, {"coordinates", {q(l.pose.x()), q(l.pose.y())}}}},
             {"properties", {{"id", id}, {"name", l.id}, {"frame", "user-map"}}}});
    }
    std::set<std::pair<int, int>> edges;
    for (size_t u = 0; u < graph.size(); ++u)
        for (const auto& e : graph.edges(u)) {
            if (e.jump)
                continue;
            const int a = nodeId.at(graph.userLightOf(u)), b = nodeId.at(graph.userLightOf(e.to));
            if (a != b)
                edges.insert({a, b});
        }
    int edgeId = 10000; // Nav2 wants edge ids distinct from node ids
    std::vector<const UserLight*> byId(user.lights.size());
    for (const auto& l : user.lights)
        byId[nodeId.at(l.id)] = &l;
    for (const auto& [a, b] : edges)
        features.push_back({{"type", "Feature"},
                            {"geometry",
                             {{"type", "MultiLineString"},
                              {"coordinates",
                               {{{q(byId[a]->pose.x()), q(byId[a]->pose.y())},
                                 {q(byId[b]->pose.x()), q(byId[b]->pose.y())}}}}}},
                            {"properties", {{"id", edgeId++}, {"startid", a}, {"endid", b}}}});
    for (const auto& r : routes) {
        nlohmann::ordered_json coords = nlohmann::ordered_json::array();
        for (const auto& w : r.waypoints)
            if (const UserLight* l = user.findLight(w.light))
                coords.push_back({q(l->pose.x() + w.offset.x()), q(l->pose.y() + w.offset.y())});
        features.push_back({{"type", "Feature"},
                            {"geometry", {{"type", "LineString"}, {"coordinates", coords}}},
                            {"properties", {{"route", r.name}}}});
    }
    return {{"type", "FeatureCollection"}, {"name", "waymark-user-map"}, {"features", features}};
}

} // namespace waymark
