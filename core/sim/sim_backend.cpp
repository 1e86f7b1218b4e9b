#include "sim/sim_backend.hpp"

#include "sim/local_pose_error.hpp"

#include "sim/corridor_graph.hpp"
#include "sim/light_faults.hpp"
#include "sim/light_truth.hpp"
#include "sim/wall_raycast.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace waymark {

SimBackend::SimBackend(const Scenario& scenario, unsigned seed, CeilingCameraSpec camera,
                       size_t wear)
    : scenario_(scenario), lit_(scenario.world),
      camera_(std::move(camera), seed * 2654435761u + 1u) {
    const auto& tour = scenario_.learn.tour;
    Pose2 start = tour.size() >= 2
                      ? walkStartPose(scenario_.world, expandWalk(scenario_.world, tour))
                      : Pose2();
    if (const auto& m = scenario_.markers) {
        // The humanoid stands where the first task starts (else at the first point to learn).
        if (!m->tasks.empty())
            start = m->tasks.front().from;
        else if (!m->learn.observation_points.empty())
            start = m->learn.observation_points.front().pose;
        HeadCameraSpec spec;
        spec.width = m->robot.camera.width, spec.height = m->robot.camera.height;
        spec.hfov_deg = m->robot.camera.hfov_deg, spec.vfov_deg = m->robot.camera.vfov_deg;
        spec.height_m = m->robot.camera.height_m;
        head_ = std::make_unique<HeadCameraRenderer>(scenario_.world, spec, seed);
        headInfo_ = {spec.intrinsics(), spec.height_m};
        if (wear > 0 && wear >= m->robot.wear.size())
            throw std::invalid_argument("the robot has " + std::to_string(m->robot.wear.size()) +
                                        " wear entries, not " + std::to_string(wear + 1));
        RobotWear steps;
        if (!m->robot.wear.empty()) {
            const auto& w = m->robot.wear[wear];
            steps = {w.heading_bias, w.heading_sd, w.distance_scale, w.distance_sd};
        }
        steps_ = std::make_unique<StepModel>(steps, Gait{m->robot.walk_speed, m->robot.turn_speed},
                                             seed * 7919u + 13u);
        walls_ = worldWalls(scenario_.world); // the sonars' echoes
    }
    if (const auto& t = scenario_.topo) {
        // The wheeled robot starts where exploration starts, facing its corridor.
        const Eigen::Vector2d a = scenario_.world.nodes.at(t->explore.start);
        const Eigen::Vector2d b = scenario_.world.nodes.at(t->explore.toward);
        start = Pose2(a, std::atan2((b - a).y(), (b - a).x()));
        depth_ = t->depth;
        depthIntrinsics_ = t->depth.intrinsics();
        walls_ = worldWalls(scenario_.world);
        depthRng_.seed(seed * 40503u + 17u);
    }
    robot_ = std::make_unique<DiffDriveRobot>(scenario_.robot, start, seed);
    truth_.push_back({0.0, start});
}

std::optional<double> SimBackend::sonarRange() const {
    if (!steps_)
        return std::nullopt;
    // Nine rays over +-20 degrees, as the two overlapping cones of the chest sonars.
    const Pose2 p = robot_->truePose();
    const Eigen::Vector2d fwd(std::cos(p.theta), std::sin(p.theta)), right(fwd.y(), -fwd.x());
    const double halfCone = 20.0 * kPi / 180.0;
    std::vector<ColumnHit> hits;
    castWallColumns(walls_, p.t, fwd, right, 9, 4.0, 4.0 / std::tan(halfCone), hits);
    double nearest = kSonarMax;
    for (size_t u = 0; u < hits.size(); ++u) {
        const double off = (double(u) - 4.0) / (4.0 / std::tan(halfCone));
        nearest = std::min(nearest, hits[u].depth * std::sqrt(1.0 + off * off));
    }
    return std::max(0.25, nearest);
}

DepthFrame SimBackend::captureDepth(int firstRow, int rows) {
    if (!depth_)
        return {};
    return renderDepth(walls_, scenario_.world.ceiling.height, robot_->truePose(), *depth_,
                       firstRow, rows, depthRng_, robot_->time());
}

void SimBackend::drive(double v, double w, double dt) {
    if (!moving_) {
        robot_->step(v, w, dt);
        truth_.push_back({robot_->time(), robot_->truePose()});
        return;
    }
    robot_->step(0.0, 0.0, dt);
    // Show the move as it goes: the turn first, then the walk (the end pose is the step
    // model's; in between it is interpolated for telemetry only).
    const double t = robot_->time() - moveStart_;
    if (t + 1e-9 >= move_.duration_s) {
        robot_->setTruePose(move_.truth);
        robot_->setOdometryPose(move_.odometry);
        moving_ = false;
    } else {
        const double turnTime = std::abs(turn_) / steps_->gait().turn_speed;
        const Pose2& end = move_.truth;
        if (t < turnTime) {
            const double f = t / turnTime;
            robot_->setTruePose(
                Pose2(moveFrom_.t, moveFrom_.theta + f * angleDiff(end.theta, moveFrom_.theta)));
        } else {
            const double f = (t - turnTime) / std::max(1e-9, move_.duration_s - turnTime);
            robot_->setTruePose(Pose2(moveFrom_.t + f * (end.t - moveFrom_.t), end.theta));
        }
    }
    truth_.push_back({robot_->time(), robot_->truePose()});
}

HeadImage SimBackend::captureHead(double head_yaw) {
    if (!head_)
        return {robot_->time(), head_yaw, {}};
    const HeadView& view = head_->render(robot_->truePose(), head_yaw, {}, ++headFrame_);
    return {robot_->time(), head_yaw, view.image.clone()};
}

bool SimBackend::walk(double turn, double distance) {
    if (!steps_ || moving_)
        return false;
    moveFrom_ = robot_->truePose();
    moveOdometryFrom_ = robot_->odometryPose();
    move_ = steps_->move(moveFrom_, moveOdometryFrom_, {turn, distance});
    turn_ = turn;
    moveStart_ = robot_->time();
    moving_ = move_.duration_s > 0;
    if (!moving_) {
        robot_->setTruePose(move_.truth);
        robot_->setOdometryPose(move_.odometry);
    }
    return true;
}

CeilingImage SimBackend::captureCeiling() {
    for (const auto& vis : camera_.visibleLights(lit_, robot_->truePose()))
        if (vis.inside)
            passed_.insert(vis.id);
    return {robot_->time(), camera_.render(lit_, robot_->truePose())};
}

void SimBackend::setLightsOff(const std::set<std::string>& dark) {
    lit_ = withLightsOff(scenario_.world, dark);
}

void SimBackend::place(const Pose2& truePose) {
    // A robot carried to a new place: its true pose jumps, its odometry does not.
    const Pose2 odo = robot_->odometryPose();
    const double t = robot_->time();
    robot_ = std::make_unique<DiffDriveRobot>(scenario_.robot, truePose, scenario_.seed + 7919u);
    robot_->setOdometryPose(odo);
    // Keep the clock running from where it was.
    robot_->advanceClock(t);
    carried_.insert(truth_.size() + forgotten_);
    truth_.push_back({t, truePose});
}

void SimBackend::forgetTruthBefore(double t) {
    // Keep the last sample at or before t: truePoseAt(t) must not change.
    auto it = std::upper_bound(truth_.begin(), truth_.end(), t + 1e-9,
                               [](double x, const auto& s) { return x < s.first; });
    if (it != truth_.begin() && std::prev(it) != truth_.begin()) {
        const auto dropped = static_cast<size_t>(std::prev(it) - truth_.begin());
        truth_.erase(truth_.begin(), std::prev(it));
        truth_.shrink_to_fit();
        forgotten_ += dropped;
        carried_.erase(carried_.begin(), carried_.lower_bound(forgotten_));
    }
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
