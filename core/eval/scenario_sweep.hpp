#pragma once

#include "eval/learning_run.hpp"
#include "sim/scenario.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// The grid a sweep runs a scenario over: every odometry noise x every light spacing x seeds.
struct SweepGrid {
    std::vector<double> noise;   // odometry noise values (the scenario's own when empty)
    std::vector<double> spacing; // light spacings, m (the world's own when empty)
    int seeds = 3;               // runs per cell, seeds scenario.seed, +1, ...
    std::optional<double> lights_off_fraction; // replaces faults.lights_off_fraction
    int jobs = 1;                              // runs in parallel
};

// One cell of the sweep: what its runs measured together.
struct SweepCell {
    double noise = 0.0, spacing = 0.0;
    int runs = 0, failed_runs = 0; // failed: learning or conversion threw
    int routes = 0, reached = 0;
    double worst_arrival_m = 0.0, median_arrival_m = 0.0;
    double median_rms_m = 0.0;       // the user map routes were drawn on
    double median_paper_rms_m = 0.0; // eq. 1-2's user map, side by side
    int duplicates_left = 0, false_merges = 0, wrong_corrections = 0;
    std::vector<std::string> errors; // why runs failed
};

// Returns the scenario with the noise, spacing (automatic lights re-placed) and seed of one run.
// Throws std::invalid_argument when a spacing is asked of a world with explicit lights.
Scenario sweepVariant(const Scenario& base, double noise, std::optional<double> spacing,
                      unsigned seed);

// Runs the scenario over the grid (learning, loop closing, conversion and driving with light
// corrections; the odometry-only baseline is skipped) and returns one cell per noise x spacing,
// in grid order. `progress` hears each finished run.
std::vector<SweepCell> runSweep(const Scenario& base, const SweepGrid& grid,
                                const ProgressFn& progress = {});

// Returns the cells as the sweep report's JSON.
nlohmann::ordered_json sweepToJson(const std::string& scenario, const SweepGrid& grid,
                                   const std::vector<SweepCell>& cells);

// Returns the cells as a plain-text table, one line per cell.
std::string sweepTable(const std::vector<SweepCell>& cells);

// Returns the smallest noise at which a spacing's routes reached drop below `share`, or nothing.
std::optional<double> sweepCliff(const std::vector<SweepCell>& cells, double spacing,
                                 double share = 0.95);

} // namespace waymark
