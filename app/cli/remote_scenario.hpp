#pragma once

#include "eval/learning_run.hpp"
#include "eval/scenario_runner.hpp"
#include "robot_client.hpp"
#include "sim/scenario.hpp"

namespace waymark::cli {

// Learns a lights map on the robot (already greeted as its controller) by driving `tour`
// (learn.start, learn.tour, learn.stop) and returns the map it then holds (map.get). Throws
// RobotError or std::runtime_error.
RobotMap learnLightsOnRobot(RobotClient& robot, const std::vector<std::string>& tour);

// Runs a scenario against a running `waymarkd --sim` over TCP, as an operator at the studio
// would: learns the tour, downloads the map, closes loops, converts every route, places the
// robot at the route's start (sim.place), tells it its pose (pose.set), uploads and drives.
// Figures that need ground truth the robot does not send (world lights passed, odometry-only
// drives) are null in the report.
// `token` goes in hello.
ScenarioOutcome runScenarioOnRobot(const Scenario& scenario, RobotClient& robot,
                                   const ProgressFn& progress,
                                   const std::optional<std::string>& token = std::nullopt);

} // namespace waymark::cli
