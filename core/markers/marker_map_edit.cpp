#include "markers/marker_map_edit.hpp"

#include "markers/global_map.hpp"

#include <algorithm>
#include <limits>

namespace waymark {

void rebuildGlobalMaps(MarkerMap& map) {
    map.global_maps = assembleGlobalMaps(map.local_maps);
}

void addLocalMap(MarkerMap& map, LocalMap local) {
    auto it = std::find_if(map.local_maps.begin(), map.local_maps.end(), [&](const LocalMap& m) {
        return m.observation_point == local.observation_point;
    });
    if (it != map.local_maps.end())
        *it = std::move(local);
    else
        map.local_maps.push_back(std::move(local));
    rebuildGlobalMaps(map);
}

bool removeLocalMap(MarkerMap& map, const std::string& name) {
    auto it = std::find_if(map.local_maps.begin(), map.local_maps.end(),
                           [&](const LocalMap& m) { return m.observation_point == name; });
    if (it == map.local_maps.end())
        return false;
    map.local_maps.erase(it);
    rebuildGlobalMaps(map);
    return true;
}

std::string addAnnotation(MarkerMap& map, int global_map_id, const std::string& text,
                          const Eigen::Vector2d& position) {
    const GlobalMap* g = nullptr;
    for (const auto& gm : map.global_maps)
        if (gm.id == global_map_id)
            g = &gm;
    if (!g)
        return {};
    std::string best;
    double best_d = std::numeric_limits<double>::infinity();
    Pose2 at;
    for (const auto& [name, pose] : g->observation_points) {
        const double d = (pose.t - position).norm();
        if (d < best_d) {
            best_d = d;
            best = name;
            at = pose;
        }
    }
    if (best.empty())
        return {};
    for (auto& m : map.local_maps)
        if (m.observation_point == best)
            m.annotations.push_back({text, at.inverse() * position});
    rebuildGlobalMaps(map);
    return best;
}

} // namespace waymark
