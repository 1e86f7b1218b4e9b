#include "sim/user_map_evaluation.hpp"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <set>

namespace waymark {

UserMapFigures evaluateUserMap(const UserMap& map, const World& world, double timeMs,
                               const RobotMap* robot) {
    UserMapFigures f;
    f.lights = static_cast<int>(map.lights.size());
    f.cycles_closed = static_cast<int>(map.cycles.size());
    for (const auto& c : map.cycles)
        if (c.kind == CycleKind::DeadEnd)
            ++f.dead_ends;
    f.time_ms = timeMs;
    std::map<std::string, int> perWorldLight;
    std::vector<Eigen::Vector2d> mapped, truth;
    for (const auto& l : map.lights) {
        if (!l.truth)
            continue;
        if (perWorldLight[*l.truth]++ > 0)
            ++f.duplicate_lights_left;
        if (const WorldLight* w = world.findLight(*l.truth)) {
            mapped.push_back(l.pose.t);
            truth.emplace_back(w->x, w->y);
        }
    }
    if (robot) {
        std::map<std::string, std::vector<std::string>> userLightsOf; // world light -> user lights
        for (const auto& l : map.lights) {
            std::set<std::string> truths;
            nlohmann::ordered_json records = nlohmann::ordered_json::array();
            for (const auto& id : l.instances) {
                const RobotMapLight* r = robot->findLight(id);
                const auto truth = r ? r->truth : std::nullopt;
                truths.insert(truth.value_or("?"));
                records.push_back(
                    {{"record", id}, {"truth", truth ? nlohmann::ordered_json(*truth) : nullptr}});
            }
            for (const auto& t : truths)
                userLightsOf[t].push_back(l.id);
            if (truths.size() > 1)
                ++f.false_merges;
            if (l.instances.size() > 1)
                f.merges.push_back({{"kind", "merged"},
                                    {"user_light", l.id},
                                    {"correct", truths.size() == 1},
                                    {"records", records}});
        }
        for (const auto& [truth, users] : userLightsOf)
            if (truth != "?" && users.size() > 1)
                f.merges.push_back(
                    {{"kind", "missed"}, {"world_light", truth}, {"user_lights", users}});
    }
    if (mapped.size() >= 2) {
        Eigen::Matrix2Xd src(2, mapped.size()), dst(2, truth.size());
        for (size_t i = 0; i < mapped.size(); ++i)
            src.col(i) = mapped[i], dst.col(i) = truth[i];
        const Eigen::Matrix3d t = Eigen::umeyama(src, dst, true);
        double sum = 0;
        for (size_t i = 0; i < mapped.size(); ++i) {
            const Eigen::Vector2d p =
                t.topLeftCorner<2, 2>() * src.col(i) + t.topRightCorner<2, 1>();
            sum += (p - dst.col(i)).squaredNorm();
        }
        f.rms_error_m = std::sqrt(sum / mapped.size());
    }
    return f;
}

nlohmann::ordered_json toJson(const UserMapFigures& f) {
    return nlohmann::ordered_json{{"lights", f.lights},
                                  {"cycles_closed", f.cycles_closed},
                                  {"dead_ends", f.dead_ends},
                                  {"duplicate_lights_left", f.duplicate_lights_left},
                                  {"rms_error_m", f.rms_error_m},
                                  {"time_ms", f.time_ms},
                                  {"false_merges", f.false_merges},
                                  {"merges", f.merges}};
}

} // namespace waymark
