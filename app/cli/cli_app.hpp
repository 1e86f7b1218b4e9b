#pragma once

#include "eval/learning_run.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace waymark::cli {

// Exit statuses of every Waymark tool (DESIGN.md §5).
enum ExitCode { kExitOk = 0, kExitFailed = 1, kExitBadInput = 2 };

// Where a command writes: results to `out`, messages and progress to `err`.
struct Io {
    std::ostream& out;
    std::ostream& err;
};

// Runs `waymark-cli` with the words after the program name; returns the exit status.
int runCli(const std::vector<std::string>& words, Io io);

// Returns a progress callback printing a line on `err` at every tenth of the work.
ProgressFn progressPrinter(std::ostream& err);

// `waymark-cli learn SCENARIO -o robot-map.json`.
int learnCommand(const std::vector<std::string>& words, Io io);
// `waymark-cli correct ROBOT_MAP -o USER_MAP`.
int correctCommand(const std::vector<std::string>& words, Io io);
// `waymark-cli route convert ...`.
int routeCommand(const std::vector<std::string>& words, Io io);
// `waymark-cli export --geojson ...`.
int exportCommand(const std::vector<std::string>& words, Io io);
// `waymark-cli scenario run SCENARIO --report R.json [--out DIR]`.
int scenarioCommand(const std::vector<std::string>& words, Io io);
// `waymark-cli markers detect IMAGE...` and `markers sheet ...`.
int markersCommand(const std::vector<std::string>& words, Io io);
// `waymark-cli markers sheet --labels A01-A40 --size 0.08 -o codes.pdf`.
int markersSheetCommand(const std::vector<std::string>& words, Io io);
// `waymark-cli markers plan WORLD -o PLANNED` (plan true) and `markers coverage WORLD`.
int markersPlanCommand(const std::vector<std::string>& words, Io io, bool plan);
// `waymark-cli markers free-floor MAP [--image PNG]`: the floor the navigator plans over.
int markersFreeFloorCommand(const std::vector<std::string>& words, Io io);
// `waymark-cli robot status --robot HOST:PORT [--tls ...]`.
int robotCommand(const std::vector<std::string>& words, Io io);
// `waymark-cli calibrate IMAGES... --board 9x6 --square 0.025 -o camera.yaml`.
int calibrateCommand(const std::vector<std::string>& words, Io io);

} // namespace waymark::cli
