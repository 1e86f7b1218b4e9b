#include "robot/sim_backend.hpp"

#include "sim/local_pose_error.hpp"

#include "sim/corridor_graph.hpp"
#include "sim/learning_evaluation.hpp"
#include "sim/learning_run.hpp"

#include <algorithm>

namespace waymark {

SimBackend::SimBackend(const Scenario& scenario, unsigned seed, CeilingCameraSpec camera)
    : scenario_(scenario), camera_(std::move(camera), seed * 2654435761u + 1u) {
    const auto& tour = scenario_.learn.tour;
    const Pose2 start = tour.size() >= 2
                            ? walkStartPose(scenario_.world, expandWalk(scenario_.world, tour))
                            : Pose2();
    robot_ = std::make_unique<DiffDriveRobot>(scenario_.robot, start, seed);
    truth_.push_back({0.0, start});
}

void SimBackend::drive(double v, double w, double dt) {
    robot_->step(v, w, dt);
    truth_.push_back({robot_->time(), robot_->truePose()});
}

CeilingImage SimBackend::captureCeiling() {
    for (const auto& vis : camera_.visibleLights(scenario_.world, robot_->truePose()))
        if (vis.inside)
            passed_.insert(vis.id);
    return {robot_->time(), camera_.render(scenario_.world, robot_->truePose())};
}

void SimBackend::place(const Pose2& truePose) {
    // A robot carried to a new place: its true pose jumps, its odometry does not.
    const Pose2 odo = robot_->odometryPose();
    const double t = robot_->time();
    robot_ = std::make_unique<DiffDriveRobot>(scenario_.robot, truePose, scenario_.seed + 7919u);
    robot_->setOdometryPose(odo);
    // Keep the clock running from where it was.
    robot_->advanceClock(t);
    truth_.push_back({t, truePose});
}

Pose2 SimBackend::truePoseAt(double t) const {
    auto it = std::upper_bound(truth_.begin(), truth_.end(), t + 1e-9,
                               [](double x, const auto& s) { return x < s.first; });
    if (it == truth_.begin())
        return truth_.front().second;
    return std::prev(it)->second;
}

bool SimBackend::startTour(const std::vector<std::string>& via, std::string& error) {
    for (const auto& n : via)
        if (!scenario_.world.nodes.count(n)) {
            error = "unknown corridor node \"" + n + "\"";
            return false;
        }
    if (via.size() < 2) {
        error = "a tour needs at least two nodes";
        return false;
    }
    std::vector<std::string> walk;
    try {
        walk = expandWalk(scenario_.world, via);
    } catch (const std::invalid_argument& e) {
        error = e.what();
        return false;
    }
    // The tour starts where the robot stands: it must be at the first node.
    if ((robot_->truePose().t - scenario_.world.nodes.at(walk.front())).norm() > 0.5) {
        error = "the robot is not at node \"" + walk.front() + "\"";
        return false;
    }
    crossings_ = scenario_.learn.mark_crossings ? crossingNodes(scenario_.world, walk)
                                                : std::set<std::string>{};
    AutopilotParams pilot;
    pilot.speed = scenario_.robot.speed;
    autopilot_ = std::make_unique<Autopilot>(scenario_.world, walk, pilot);
    return true;
}

std::optional<std::pair<double, double>> SimBackend::tourCommand() {
    if (!autopilot_)
        return std::nullopt;
    if (auto node = autopilot_->takeArrival(); node && crossings_.count(*node))
        pendingMark_ = node;
    if (autopilot_->done()) {
        autopilot_.reset();
        return std::nullopt;
    }
    const DriveCommand c = autopilot_->update(robot_->truePose());
    return std::pair{c.v, c.w};
}

void SimBackend::labelTruth(RobotMap& map) const {
    std::vector<Pose2> rows;
    rows.reserve(map.trajectory.size());
    for (const auto& row : map.trajectory)
        rows.push_back(truePoseAt(row.t));
    assignTruth(map, rows, scenario_.world);
}

std::optional<double> SimBackend::localPoseError(const Pose2& estimate, const RobotMap& map) const {
    return waymark::localPoseError(estimate, robot_->truePose(), map, scenario_.world);
}

std::optional<std::string> SimBackend::takeTourMark() {
    auto m = std::move(pendingMark_);
    pendingMark_.reset();
    return m;
}

} // namespace waymark
