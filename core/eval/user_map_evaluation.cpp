#include "eval/user_map_evaluation.hpp"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <set>

namespace waymark {

namespace {

// Whether the user map turns record `b`'s frame against record `a`'s within a quarter turn of
// the truth (rows' heading corrections compared, user map against ground truth).
bool halfTurnRight(const UserMap& map, const RobotMap& robot, const std::vector<Pose2>& truth,
                   const RobotMapLight& a, const RobotMapLight& b) {
    const size_t ra = a.index, rb = b.index;
    if (ra >= truth.size() || rb >= truth.size() || ra >= map.trajectory.size() ||
        rb >= map.trajectory.size())
        return true;
    auto correction = [&](const Pose2& row, size_t r) {
        return angleDiff(row.theta, robot.trajectory[r].pose.theta);
    };
    const double chosen =
        correction(map.trajectory[rb].pose, rb) - correction(map.trajectory[ra].pose, ra);
    const double real = correction(truth[rb], rb) - correction(truth[ra], ra);
    return std::abs(angleDiff(chosen, real)) < kPi / 2;
}

} // namespace

UserMapFigures evaluateUserMap(const UserMap& map, const World& world, double timeMs,
                               const RobotMap* robot, const std::vector<Pose2>* truthRows) {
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
            nlohmann::ordered_json wrongTurns = nlohmann::ordered_json::array();
            if (truthRows && !l.instances.empty())
                if (const RobotMapLight* first = robot->findLight(l.instances[0]))
                    for (size_t k = 1; k < l.instances.size(); ++k)
                        if (const RobotMapLight* r = robot->findLight(l.instances[k]);
                            r && !halfTurnRight(map, *robot, *truthRows, *first, *r))
                            wrongTurns.push_back(r->id);
            f.wrong_half_turns += static_cast<int>(wrongTurns.size());
            if (l.instances.size() > 1) {
                f.merges.push_back({{"kind", "merged"},
                                    {"user_light", l.id},
                                    {"correct", truths.size() == 1},
                                    {"records", records}});
                if (!wrongTurns.empty())
                    f.merges.back()["wrong_half_turn"] = wrongTurns;
            }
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
                                  {"wrong_half_turns", f.wrong_half_turns},
                                  {"merges", f.merges}};
}

} // namespace waymark
