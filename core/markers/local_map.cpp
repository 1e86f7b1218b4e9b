#include "markers/local_map.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace waymark {

std::string automaticObservationPointName(const std::vector<LocalMap>& existing) {
    std::set<std::string> used;
    for (const auto& m : existing)
        used.insert(m.observation_point);
    for (int n = 1;; ++n) {
        std::string name = "P" + std::to_string(n);
        if (!used.count(name))
            return name;
    }
}

LocalMapBuild buildLocalMap(const std::string& name, const std::vector<CodeObservation>& codes,
                            const CameraIntrinsics& camera, double camera_height,
                            const CodeAveragingParams& params) {
    // Merge by label, keeping first-seen order so the map reads in sweep order.
    std::vector<std::string> order;
    std::map<std::string, CodeObservation> merged;
    for (const auto& c : codes) {
        auto [it, fresh] = merged.try_emplace(c.label, c);
        if (fresh)
            order.push_back(c.label);
        else
            it->second.samples.insert(it->second.samples.end(), c.samples.begin(), c.samples.end());
    }
    LocalMapBuild out;
    out.map.observation_point = name;
    for (const auto& label : order) {
        const auto& c = merged.at(label);
        const AveragedCode avg = averageCodeSamples(label, c.samples, c.size_m, c.height_m, camera,
                                                    camera_height, params);
        if (avg.code)
            out.map.codes.push_back(*avg.code);
        else
            out.rejected.push_back({label, avg.rejection});
    }
    return out;
}

} // namespace waymark
