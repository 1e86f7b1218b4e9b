#include "robot/robot_runtime.hpp"

#include "io/input_error.hpp"
#include "io/json_file.hpp"
#include "io/sha256.hpp"
#include "nav/light_localizer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace waymark {

const char* toString(RobotState state) {
    switch (state) {
    case RobotState::Idle:
        return "idle";
    case RobotState::Learning:
        return "learning";
    case RobotState::Navigating:
        return "navigating";
    case RobotState::Paused:
        return "paused";
    case RobotState::Stopped:
        return "stopped";
    }
    return "?";
}

RobotRuntime::RobotRuntime(std::unique_ptr<RobotBackend> backend, RuntimeConfig config)
    : backend_(std::move(backend)), config_(std::move(config)), rng_(config_.seed) {
    estimator_.addOdometry(backend_->time(), backend_->odometry());
}

void RobotRuntime::log(const std::string& level, const std::string& message) {
    events_.push_back({"event.log", {{"level", level}, {"message", message}}});
}

std::vector<RuntimeEvent> RobotRuntime::takeEvents() {
    std::vector<RuntimeEvent> out;
    out.swap(events_);
    return out;
}

const Mission* RobotRuntime::mission(const std::string& id) const {
    const auto it = missions_.find(id);
    return it == missions_.end() ? nullptr : &it->second;
}

void RobotRuntime::tick() {
    double v = 0, w = 0;
    if (state_ == RobotState::Learning) {
        if (tourRunning_) {
            if (auto cmd = backend_->tourCommand()) {
                std::tie(v, w) = *cmd;
            } else {
                tourRunning_ = false;
                events_.push_back({"event.learn", {{"state", "tour-done"}}});
                log("info", "learning tour done");
            }
            if (auto mark = backend_->takeTourMark())
                pendingMark_ = mark;
        } else if (backend_->time() - teleopAt_ <= config_.teleop_timeout) {
            v = teleopV_, w = teleopW_;
        }
    } else if (state_ == RobotState::Navigating && executor_) {
        const TrackerOutput out = executor_->control(estimator_);
        v = out.v, w = out.w;
    } else if (state_ == RobotState::Idle &&
               backend_->time() - teleopAt_ <= config_.teleop_timeout) {
        v = teleopV_, w = teleopW_;
    }
    backend_->drive(v, w, config_.dt);
    lastV_ = v, lastW_ = w;
    estimator_.addOdometry(backend_->time(), backend_->odometry());
    if (state_ == RobotState::Learning)
        tickLearning();
    if (state_ == RobotState::Navigating)
        tickNavigating();
}

void RobotRuntime::tickLearning() {
    builder_->addOdometry(backend_->time(), backend_->odometry());
    if (backend_->time() + 1e-9 >= nextCapture_) {
        nextCapture_ = backend_->time() + config_.camera_period;
        builder_->addFrame(backend_->captureCeiling().image);
        // The operator's label names the light under the robot: apply it after a frame.
        if (pendingMark_) {
            builder_->markCrossing(*pendingMark_);
            pendingMark_.reset();
        }
    }
}

void RobotRuntime::tickNavigating() {
    const double now = backend_->time();
    // Detections whose processing time has elapsed correct the pose at their exposure time.
    while (!pending_.empty() && pending_.front().ready <= now + 1e-9) {
        PendingImage img = std::move(pending_.front());
        pending_.pop_front();
        const DetectionResult det =
            detectLight(img.image, backend_->camera(), config_.builder.detector);
        const auto then = estimator_.poseAt(img.t);
        if (!det.light || !then)
            continue; // no light found: carry on with odometry
        const RobotMapLight& light = map_->lights[img.light];
        const Pose2 measured = poseFromLight(light.pose, *det.light, backend_->camera(),
                                             map_->metres_per_pixel, then->theta);
        const auto& nav = config_.nav;
        if ((measured.t - then->t).norm() > nav.gate_distance ||
            std::abs(angleDiff(measured.theta, then->theta)) > nav.gate_angle) {
            log("warning", "light " + light.id + " seen where it should not be: ignored");
            continue;
        }
        char line[160];
        std::snprintf(line, sizeof line,
                      "light %s: estimate (%.2f, %.2f, %.3f) corrected toward (%.2f, %.2f, %.3f)",
                      light.id.c_str(), then->x(), then->y(), then->theta, measured.x(),
                      measured.y(), measured.theta);
        log("debug", line);
        estimator_.fuse(img.t, measured, nav.position_gain, nav.heading_gain);
        executor_->markUsed(img.light);
        ++corrections_;
    }
    if (const auto wp = executor_->takeReachedWaypoint())
        events_.push_back(
            {"event.mission", {{"id", activeMission_}, {"state", "running"}, {"waypoint", *wp}}});
    if (executor_->state() == MissionState::Done) {
        finishMission("done", "");
        return;
    }
    if (executor_->state() == MissionState::Failed) {
        finishMission("failed", "a jump names a light the map does not hold");
        return;
    }
    if (now + 1e-9 >= nextCapture_) {
        if (const auto k = executor_->wantedLight(estimator_.pose())) {
            nextCapture_ = now + config_.camera_period;
            std::uniform_real_distribution<double> delay(config_.delay_min, config_.delay_max);
            CeilingImage img = backend_->captureCeiling();
            pending_.push_back({img.t, img.t + delay(rng_), *k, std::move(img.image)});
        }
    }
}

void RobotRuntime::finishMission(const std::string& state, const std::string& reason) {
    nlohmann::ordered_json body{{"id", activeMission_}, {"state", state}};
    if (!reason.empty())
        body["reason"] = reason;
    events_.push_back({"event.mission", body});
    log(state == "done" ? "info" : "warning",
        "mission " + activeMission_ + " " + state + (reason.empty() ? "" : ": " + reason));
    executor_.reset();
    pending_.clear();
    state_ = state == "done" || state == "aborted" ? RobotState::Idle : RobotState::Stopped;
}

CommandResult RobotRuntime::startLearning(const std::string& modality) {
    if (modality != "lights")
        return CommandError{"bad-request",
                            "modality \"" + modality + "\" is not supported (lights)"};
    if (state_ != RobotState::Idle && state_ != RobotState::Stopped)
        return CommandError{"bad-state",
                            std::string("cannot start learning while ") + toString(state_)};
    builder_ = std::make_unique<RobotMapBuilder>(backend_->camera(), config_.builder);
    builder_->addOdometry(backend_->time(), backend_->odometry());
    nextCapture_ = backend_->time();
    tourRunning_ = false;
    pendingMark_.reset();
    state_ = RobotState::Learning;
    log("info", "learning started");
    return std::nullopt;
}

CommandResult RobotRuntime::markCrossing(const std::string& label) {
    if (state_ != RobotState::Learning)
        return CommandError{"bad-state", "not learning"};
    if (label.empty())
        return CommandError{"bad-request", "learn.mark: empty crossing label"};
    if (!builder_->markCrossing(label))
        return CommandError{"bad-state",
                            "no light seen yet: drive under the crossing's light first"};
    return std::nullopt;
}

CommandResult RobotRuntime::teleop(double v, double w) {
    if (state_ != RobotState::Learning && state_ != RobotState::Idle)
        return CommandError{"bad-state",
                            std::string("teleop is refused while ") + toString(state_)};
    if (std::abs(v) > 1.0 || std::abs(w) > 2.0)
        return CommandError{"bad-request", "teleop: |v| <= 1 m/s and |w| <= 2 rad/s"};
    teleopV_ = v, teleopW_ = w, teleopAt_ = backend_->time();
    return std::nullopt;
}

CommandResult RobotRuntime::startTour(const std::vector<std::string>& via) {
    if (state_ != RobotState::Learning)
        return CommandError{"bad-state", "learn.tour needs learning"};
    if (!backend_->simulated())
        return CommandError{"not-simulated", "learn.tour needs a simulated robot"};
    std::string error;
    if (!backend_->startTour(via, error))
        return CommandError{"bad-request", "learn.tour: " + error};
    tourRunning_ = true;
    return std::nullopt;
}

CommandResult RobotRuntime::stopLearning(std::string& mapId) {
    if (state_ != RobotState::Learning)
        return CommandError{"bad-state", "not learning"};
    RobotMap map;
    try {
        map = builder_->finish();
        backend_->labelTruth(map); // simulation only: which world light each record is
    } catch (const std::exception& e) {
        state_ = RobotState::Idle;
        return CommandError{"learning-failed", e.what()};
    }
    setMap(map);
    mapId = map_->map_id;
    log("info", "map " + mapId.substr(0, 12) + " learned: " + std::to_string(map_->lights.size()) +
                    " lights");
    return std::nullopt;
}

void RobotRuntime::setMap(const RobotMap& map) {
    map_ = map;
    missions_.clear();
    builder_.reset();
    tourRunning_ = false;
    state_ = RobotState::Idle;
}

CommandResult RobotRuntime::setPose(const Pose2& pose) {
    if (state_ == RobotState::Navigating || state_ == RobotState::Learning)
        return CommandError{"bad-state",
                            std::string("cannot set the pose while ") + toString(state_)};
    estimator_.setPose(pose);
    return std::nullopt;
}

CommandResult RobotRuntime::uploadMission(const std::string& missionJson, const std::string& sha256,
                                          std::string& missionId) {
    std::string given = sha256;
    std::transform(given.begin(), given.end(), given.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (given != sha256Hex(missionJson))
        return CommandError{"checksum", "sha256 does not match the mission_json bytes"};
    Mission m;
    try {
        m = parseMission(parseOrderedJsonText(missionJson, "mission_json"), "mission_json");
    } catch (const InputError& e) {
        return CommandError{"bad-mission", e.what()};
    }
    if (!map_)
        return CommandError{"no-map", "the robot has no map: learn one first"};
    if (m.map_id != map_->map_id)
        return CommandError{"map-mismatch", "the mission is for map " + m.map_id.substr(0, 12) +
                                                "…, the robot's map is " +
                                                map_->map_id.substr(0, 12) + "…"};
    for (size_t i = 0; i < m.steps.size(); ++i)
        if (const auto* j = std::get_if<JumpStep>(&m.steps[i]))
            for (const auto& id : {j->from_light, j->to_light})
                if (!map_->findLight(id))
                    return CommandError{"bad-mission", "mission_json: /steps/" + std::to_string(i) +
                                                           ": unknown light \"" + id + "\""};
    if (m.counts().first == 0)
        return CommandError{"bad-mission", "mission_json: no segment to drive"};
    missionId = "m" + std::to_string(nextMission_++);
    missions_[missionId] = std::move(m);
    return std::nullopt;
}

CommandResult RobotRuntime::startMission(const std::string& missionId) {
    const auto it = missions_.find(missionId);
    if (it == missions_.end())
        return CommandError{"unknown-mission", "no mission \"" + missionId + "\""};
    if (state_ != RobotState::Idle && state_ != RobotState::Stopped)
        return CommandError{"bad-state",
                            std::string("cannot start a mission while ") + toString(state_)};
    const SegmentStep* first = nullptr;
    for (const auto& s : it->second.steps)
        if ((first = std::get_if<SegmentStep>(&s)))
            break;
    const double d = (estimator_.pose().t - first->from).norm();
    if (d > config_.start_tolerance)
        return CommandError{"not-at-start", "the pose estimate is " + std::to_string(d) +
                                                " m from the mission's first point (limit " +
                                                std::to_string(config_.start_tolerance) + " m)"};
    activeMission_ = missionId;
    executor_ = std::make_unique<MissionExecutor>(it->second, *map_, config_.nav);
    pending_.clear();
    corrections_ = 0;
    nextCapture_ = backend_->time();
    state_ = RobotState::Navigating;
    events_.push_back({"event.mission", {{"id", missionId}, {"state", "running"}}});
    return std::nullopt;
}

CommandResult RobotRuntime::pause() {
    if (state_ != RobotState::Navigating)
        return CommandError{"bad-state", "no mission is running"};
    state_ = RobotState::Paused;
    pending_.clear(); // images in flight refer to a motion that stopped; take new ones
    return std::nullopt;
}

CommandResult RobotRuntime::resume() {
    if (state_ != RobotState::Paused)
        return CommandError{"bad-state", "no mission is paused"};
    state_ = RobotState::Navigating;
    return std::nullopt;
}

CommandResult RobotRuntime::abort() {
    if (state_ != RobotState::Navigating && state_ != RobotState::Paused)
        return CommandError{"bad-state", "no mission to abort"};
    finishMission("aborted", "aborted by the operator");
    return std::nullopt;
}

void RobotRuntime::estop() {
    if (executor_)
        finishMission("aborted", "emergency stop");
    tourRunning_ = false;
    teleopAt_ = -1e9;
    if (state_ == RobotState::Learning) {
        builder_.reset();
        log("warning", "emergency stop: learning abandoned");
    }
    state_ = RobotState::Stopped;
}

void RobotRuntime::controllerLost() {
    if (state_ == RobotState::Navigating || state_ == RobotState::Paused) {
        finishMission("aborted", "controller disconnected");
        state_ = RobotState::Stopped;
    }
    teleopAt_ = -1e9;
    if (tourRunning_)
        tourRunning_ = false;
}

Telemetry RobotRuntime::telemetry() const {
    Telemetry t;
    t.t = backend_->time();
    t.state = state_;
    t.pose = estimator_.pose();
    t.v = lastV_, t.w = lastW_;
    t.mission_id = activeMission_;
    if (executor_)
        t.step = executor_->step(), t.progress = executor_->progress();
    t.corrections = corrections_;
    t.truth_pose = backend_->truePose();
    // Against the map being navigated; while learning the map is the estimate itself.
    if (map_ && state_ != RobotState::Learning)
        t.pose_error_m = backend_->localPoseError(t.pose, *map_);
    return t;
}

} // namespace waymark
