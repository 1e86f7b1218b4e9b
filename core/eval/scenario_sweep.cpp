#include "eval/scenario_sweep.hpp"

#include "eval/scenario_runner.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace waymark {
namespace {

double median(std::vector<double> v) {
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// What one run of the grid measured.
struct RunResult {
    bool ok = false;
    std::string error;
    std::vector<double> arrivals;
    int routes = 0, reached = 0, duplicates = 0, false_merges = 0, wrong = 0;
    double rms = 0.0, paper_rms = 0.0;
};

} // namespace

Scenario sweepVariant(const Scenario& base, double noise, std::optional<double> spacing,
                      unsigned seed) {
    Scenario s = base;
    s.robot.odometry.noise = noise;
    s.seed = seed;
    if (spacing) {
        if (!s.world.lights_automatic)
            throw std::invalid_argument("--spacing needs a world whose lights are placed "
                                        "automatically (world \"" +
                                        s.world.name + "\" lists its lights)");
        s.world.ceiling.spacing = *spacing;
        s.world.lights = placeAutomaticLights(s.world);
    }
    return s;
}

std::vector<SweepCell> runSweep(const Scenario& base, const SweepGrid& grid,
                                const ProgressFn& progress) {
    const std::vector<double> noises =
        grid.noise.empty() ? std::vector<double>{base.robot.odometry.noise} : grid.noise;
    std::vector<std::optional<double>> spacings;
    for (double s : grid.spacing)
        spacings.emplace_back(s);
    if (spacings.empty())
        spacings.emplace_back(std::nullopt);
    const int seeds = std::max(1, grid.seeds);
    // Variants are made up front so that a bad spacing fails before any work is done.
    struct Job {
        size_t cell;
        Scenario scenario;
    };
    std::vector<Job> jobs;
    std::vector<SweepCell> cells;
    for (const auto& spacing : spacings)
        for (double noise : noises) {
            SweepCell c;
            c.noise = noise;
            c.spacing = spacing.value_or(base.world.ceiling.spacing);
            cells.push_back(c);
            for (int k = 0; k < seeds; ++k) {
                Scenario v =
                    sweepVariant(base, noise, spacing, base.seed + static_cast<unsigned>(k));
                if (grid.lights_off_fraction)
                    v.faults.lights_off_fraction = *grid.lights_off_fraction;
                jobs.push_back({cells.size() - 1, std::move(v)});
            }
        }

    std::vector<RunResult> results(jobs.size());
    std::atomic<size_t> next{0};
    std::atomic<size_t> done{0};
    std::mutex progressMutex;
    auto worker = [&] {
        SimulationSettings settings;
        settings.odometry_baseline = false;
        for (size_t i = next++; i < jobs.size(); i = next++) {
            RunResult& r = results[i];
            try {
                const ScenarioOutcome out = runScenario(jobs[i].scenario, settings);
                r.ok = true;
                r.rms = out.user_map_figures.rms_error_m;
                r.paper_rms = out.paper_rms_error_m;
                r.duplicates = out.user_map_figures.duplicate_lights_left;
                r.false_merges = out.user_map_figures.false_merges;
                for (const auto& cr : out.routes) {
                    ++r.routes;
                    r.reached += cr.with.reached ? 1 : 0;
                    r.arrivals.push_back(cr.with.arrival_error_m);
                    r.wrong += cr.with.wrong_corrections;
                }
            } catch (const std::exception& e) {
                r.error = e.what();
            }
            const size_t n = ++done;
            if (progress) {
                std::lock_guard lock(progressMutex);
                char line[200];
                std::snprintf(line, sizeof line, "sweep: %zu of %zu runs (noise %.4g, seed %u)%s",
                              n, jobs.size(), jobs[i].scenario.robot.odometry.noise,
                              jobs[i].scenario.seed, r.ok ? "" : " failed");
                progress(static_cast<double>(n) / jobs.size(), line);
            }
        }
    };
    const int threads = std::clamp(grid.jobs, 1, 64);
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(worker);
    worker();
    for (auto& t : pool)
        t.join();

    std::vector<std::vector<double>> arrivals(cells.size()), rms(cells.size()),
        paperRms(cells.size());
    for (size_t i = 0; i < jobs.size(); ++i) {
        SweepCell& c = cells[jobs[i].cell];
        const RunResult& r = results[i];
        ++c.runs;
        if (!r.ok) {
            ++c.failed_runs;
            c.errors.push_back("seed " + std::to_string(jobs[i].scenario.seed) + ": " + r.error);
            c.routes += static_cast<int>(base.routes.size());
            continue;
        }
        c.routes += r.routes;
        c.reached += r.reached;
        c.duplicates_left += r.duplicates;
        c.false_merges += r.false_merges;
        c.wrong_corrections += r.wrong;
        for (double a : r.arrivals) {
            arrivals[jobs[i].cell].push_back(a);
            c.worst_arrival_m = std::max(c.worst_arrival_m, a);
        }
        rms[jobs[i].cell].push_back(r.rms);
        paperRms[jobs[i].cell].push_back(r.paper_rms);
    }
    for (size_t c = 0; c < cells.size(); ++c) {
        cells[c].median_arrival_m = median(arrivals[c]);
        cells[c].median_rms_m = median(rms[c]);
        cells[c].median_paper_rms_m = median(paperRms[c]);
    }
    return cells;
}

nlohmann::ordered_json sweepToJson(const std::string& scenario, const SweepGrid& grid,
                                   const std::vector<SweepCell>& cells) {
    nlohmann::ordered_json j{
        {"format", "waymark-sweep"}, {"version", 1}, {"scenario", scenario}, {"seeds", grid.seeds}};
    j["lights_off_fraction"] =
        grid.lights_off_fraction ? nlohmann::ordered_json(*grid.lights_off_fraction) : nullptr;
    auto& out = j["cells"] = nlohmann::ordered_json::array();
    for (const auto& c : cells)
        out.push_back({{"noise", c.noise},
                       {"spacing", c.spacing},
                       {"runs", c.runs},
                       {"failed_runs", c.failed_runs},
                       {"routes", c.routes},
                       {"reached", c.reached},
                       {"worst_arrival_error_m", c.worst_arrival_m},
                       {"median_arrival_error_m", c.median_arrival_m},
                       {"median_user_map_rms_m", c.median_rms_m},
                       {"median_user_map_rms_eq12_m", c.median_paper_rms_m},
                       {"duplicate_lights_left", c.duplicates_left},
                       {"false_merges", c.false_merges},
                       {"wrong_corrections", c.wrong_corrections},
                       {"errors", c.errors}});
    for (double s : grid.spacing.empty() ? std::vector<double>{cells.empty() ? 0 : cells[0].spacing}
                                         : grid.spacing) {
        const auto cliff = sweepCliff(cells, s);
        j["cliff"][std::to_string(s)] = cliff ? nlohmann::ordered_json(*cliff) : nullptr;
    }
    return j;
}

std::string sweepTable(const std::vector<SweepCell>& cells) {
    std::ostringstream out;
    char line[256];
    std::snprintf(line, sizeof line, "%-8s %-8s %-9s %-10s %-11s %-8s %-9s %-5s %-6s %-5s\n",
                  "noise", "spacing", "reached", "worst m", "median m", "rms m", "rms eq12", "dup",
                  "false", "wrong");
    out << line;
    for (const auto& c : cells) {
        char reached[32];
        std::snprintf(reached, sizeof reached, "%d/%d", c.reached, c.routes);
        std::snprintf(line, sizeof line,
                      "%-8.4g %-8.3g %-9s %-10.3f %-11.3f %-8.3f %-9.3f %-5d %-6d %-5d%s\n",
                      c.noise, c.spacing, reached, c.worst_arrival_m, c.median_arrival_m,
                      c.median_rms_m, c.median_paper_rms_m, c.duplicates_left, c.false_merges,
                      c.wrong_corrections, c.failed_runs ? "  (runs failed)" : "");
        out << line;
    }
    return out.str();
}

std::optional<double> sweepCliff(const std::vector<SweepCell>& cells, double spacing,
                                 double share) {
    std::optional<double> cliff;
    for (const auto& c : cells)
        if (std::abs(c.spacing - spacing) < 1e-9 && c.routes > 0 && c.reached < share * c.routes &&
            (!cliff || c.noise < *cliff))
            cliff = c.noise;
    return cliff;
}

} // namespace waymark
