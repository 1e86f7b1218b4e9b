#include "eval/topo_sweep.hpp"

#include "eval/topo_scenario_runner.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace waymark {

nlohmann::ordered_json runTopoSweep(const Scenario& scenario, const TopoSweepGrid& grid,
                                    const std::function<void(const std::string&)>& progress) {
    using Json = nlohmann::ordered_json;
    if (!scenario.topo)
        throw std::invalid_argument("not a topological scenario");
    const std::vector<double> noises =
        grid.noise.empty() ? std::vector<double>{scenario.robot.odometry.noise} : grid.noise;
    Json cells = Json::array();
    for (const std::string& rule : grid.rules) {
        if (rule != "fused" && rule != "paper")
            throw std::invalid_argument("unknown rule \"" + rule + "\" (expected fused, paper)");
        for (double noise : noises) {
            int runs = 0, ok = 0, passes = 0, correct = 0, doors = 0, spurious = 0, iso = 0,
                falseClosures = 0, loc = 0, locOk = 0, tasks = 0, reached = 0, missed = 0,
                contacts = 0;
            double worst = 0.0;
            for (int k = 0; k < grid.seeds; ++k) {
                Scenario s = scenario;
                s.seed = scenario.seed + unsigned(k);
                s.robot.odometry.noise = noise;
                s.topo->fuse_lengths = rule == "fused";
                if (progress)
                    progress(rule + " noise " + std::to_string(noise) + " seed " +
                             std::to_string(s.seed));
                const Json r = runTopoScenario(s).report;
                ++runs;
                const Json& c = r["classification"];
                const Json& m = r["map"];
                passes += c["passes"].get<int>();
                correct += c["correct"].get<int>();
                doors += c["door_false_outlets"].get<int>();
                spurious += c["spurious"].get<int>();
                iso += m["isomorphic_to_truth"].get<bool>() ? 1 : 0;
                falseClosures += m["false_closures"].get<int>();
                missed += c["missed"].get<int>();
                contacts += r["safety"]["contacts"].get<int>();
                bool all = m["isomorphic_to_truth"].get<bool>() && m["false_closures"] == 0 &&
                           c["missed"] == 0 && r["safety"]["contacts"] == 0;
                for (const Json& l : r["localization"]) {
                    ++loc;
                    const bool right = l.value("correct", false);
                    locOk += right ? 1 : 0;
                    all = all && right;
                }
                for (const Json& t : r["tasks"]) {
                    ++tasks;
                    const bool done = t.value("reached", false);
                    reached += done ? 1 : 0;
                    all = all && done;
                    worst = std::max(worst, t.value("final_error_m", 1e9));
                }
                ok += all ? 1 : 0;
            }
            cells.push_back({{"rule", rule},
                             {"noise", noise},
                             {"runs", runs},
                             {"runs_ok", ok},
                             {"passes", passes},
                             {"correct", correct},
                             {"spurious", spurious},
                             {"missed", missed},
                             {"contacts", contacts},
                             {"door_false_outlets", doors},
                             {"maps_isomorphic", iso},
                             {"false_closures", falseClosures},
                             {"localized", locOk},
                             {"starts", loc},
                             {"tasks_reached", reached},
                             {"tasks", tasks},
                             // null when no task got as far as an arrival
                             {"worst_final_error_m", worst < 1e8 ? Json(worst) : Json(nullptr)}});
        }
    }
    return Json{
        {"format", "waymark-topo-sweep"}, {"version", 1},        {"scenario", scenario.name},
        {"first_seed", scenario.seed},    {"seeds", grid.seeds}, {"cells", cells}};
}

std::string topoSweepTable(const nlohmann::ordered_json& report) {
    std::string out = "rule    noise  runs ok  classified  missed  doors  maps  false  contacts  "
                      "localised  tasks  worst error\n";
    char line[256];
    for (const auto& c : report["cells"]) {
        const auto w = c["worst_final_error_m"];
        char num[32] = "n/a";
        if (w.is_number())
            std::snprintf(num, sizeof num, "%.2f m", w.get<double>());
        const std::string worst = num;
        std::snprintf(
            line, sizeof line,
            "%-6s  %.3f  %4d %-3d %5d/%-5d  %6d  %5d  %2d/%-2d %5d  %8d  %4d/%-4d  %2d/%-3d "
            "%s\n",
            c["rule"].get<std::string>().c_str(), c["noise"].get<double>(), c["runs"].get<int>(),
            c["runs_ok"].get<int>(), c["correct"].get<int>(), c["passes"].get<int>(),
            c["missed"].get<int>(), c["door_false_outlets"].get<int>(),
            c["maps_isomorphic"].get<int>(), c["runs"].get<int>(), c["false_closures"].get<int>(),
            c["contacts"].get<int>(), c["localized"].get<int>(), c["starts"].get<int>(),
            c["tasks_reached"].get<int>(), c["tasks"].get<int>(), worst.c_str());
        out += line;
    }
    return out;
}

} // namespace waymark
