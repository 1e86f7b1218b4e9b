#include "robot/robot_runtime.hpp"

#include "base/input_error.hpp"
#include "base/json_file.hpp"
#include "base/sha256.hpp"
#include "markers/code_detector.hpp"
#include "markers/code_pose.hpp"
#include "markers/head_geometry.hpp"
#include "markers/local_map.hpp"
#include "markers/marker_map_edit.hpp"
#include "markers/marker_map_io.hpp"
#include "nav/light_correction.hpp"
#include "nav/light_localizer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace waymark {

RobotRuntime::RobotRuntime(std::unique_ptr<RobotBackend> backend, RuntimeConfig config)
    : backend_(std::move(backend)), config_(std::move(config)), rng_(config_.seed) {
    estimator_.addOdometry(backend_->time(), backend_->odometry());
    lastOdometry_ = backend_->odometry();
}

void RobotRuntime::trace(NavTraceEvent event) {
    constexpr size_t kMaxTrace = 20000; // a long mission keeps its beginning; the log has the rest
    if (navTrace_.size() < kMaxTrace)
        navTrace_.push_back(std::move(event));
}

void RobotRuntime::log(const std::string& level, const std::string& message) {
    events_.push_back(protocol::LogEvent{
        protocol::logLevelFromString(level).value_or(protocol::LogLevel::Info), message});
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
    if (state_ == RobotState::Learning && sweep_) {
        // The robot stands still while its head sweeps.
    } else if (state_ == RobotState::Learning) {
        if (tourRunning_) {
            if (auto cmd = backend_->tourCommand()) {
                std::tie(v, w) = *cmd;
            } else {
                tourRunning_ = false;
                events_.push_back(
                    protocol::LearnEvent{"tour-done", nlohmann::ordered_json::object()});
                log("info", "learning tour done");
            }
            if (auto mark = backend_->takeTourMark())
                pendingMark_ = mark;
        } else if (backend_->time() - teleopAt_ <= config_.teleop_timeout) {
            v = teleopV_, w = teleopW_;
        }
    } else if (navigator_) {
        // Markers missions move by walk() commands, which drive() carries out.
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
    travelled_ += (backend_->odometry().t - lastOdometry_.t).norm();
    lastOdometry_ = backend_->odometry();
    if (state_ == RobotState::Learning)
        modality_ == "markers" ? tickMarkerLearning() : tickLearning();
    if (state_ == RobotState::Navigating)
        navigator_ ? tickMarkerNavigating() : tickNavigating();
}

bool RobotRuntime::headBusy() const {
    return backend_->time() + 1e-9 < headFreeAt_;
}

std::vector<DetectedCode> RobotRuntime::lookWithHead(double yaw) {
    const HeadImage img = backend_->captureHead(yaw);
    // The next image waits for this one's processing and for the head to pan.
    headFreeAt_ = backend_->time() + config_.head_image_s +
                  std::abs(yaw - headYaw_) / std::max(1e-6, config_.head_speed);
    headYaw_ = yaw;
    if (img.image.empty())
        return {};
    return detectCodes(img.image, config_.code_detector).codes;
}

std::vector<CodeInBody> RobotRuntime::codesInBody(const std::vector<DetectedCode>& codes,
                                                  double yaw) const {
    std::vector<CodeInBody> out;
    const HeadCameraInfo* head = backend_->headCamera();
    if (!head)
        return out;
    for (const DetectedCode& c : codes)
        if (const auto pose = estimateCodePose(c.corners, config_.code_size, head->intrinsics))
            out.push_back({c.label, planarCodeInBody(pose->camera_from_code, yaw, head->height_m)});
    return out;
}

void RobotRuntime::tickMarkerLearning() {
    if (!sweep_ || headBusy())
        return;
    if (const auto yaw = sweep_->nextYaw()) {
        sweep_->addImage(lookWithHead(*yaw));
        return;
    }
    LocalMapBuild build = sweep_->finish();
    protocol::LearnMarkReply point;
    point.observation_point = sweep_->name();
    for (const auto& c : build.map.codes)
        point.codes.push_back(c.label);
    for (const auto& r : build.rejected)
        point.rejected.push_back({r.label, r.reason});
    point.added = !build.map.codes.empty();
    if (point.added)
        addLocalMap(markerLearning_, build.map);
    point.images = std::int64_t(sweep_->images());
    point.global_maps = std::int64_t(markerLearning_.global_maps.size());
    events_.push_back(protocol::LearnEvent{"observation-point", protocol::toFields(point)});
    log(point.added ? "info" : "warning",
        "observation point " + sweep_->name() + ": " + std::to_string(point.codes.size()) +
            " codes mapped, " + std::to_string(point.rejected.size()) + " rejected" +
            (point.added ? "" : " (not added: no code mapped)"));
    markOutcomes_.push_back({sweepTicket_, std::nullopt, std::move(point)});
    sweep_.reset();
}

void RobotRuntime::tickMarkerNavigating() {
    if (backend_->walking())
        return;
    if (walkIssued_) {
        walkIssued_ = false;
        navigator_->walkDone();
        markerPose_ = navigator_->estimate();
    }
    const MarkerNavRequest req = navigator_->request();
    if (req.kind == MarkerNavRequestKind::Done)
        return finishMission("done", "");
    if (req.kind == MarkerNavRequestKind::Failed)
        return finishMission("failed", navigator_->result().failure);
    if (headBusy())
        return; // the last image is still being processed
    if (req.kind == MarkerNavRequestKind::Walk) {
        if (!backend_->walk(req.turn, req.distance))
            return finishMission("failed", "the robot cannot execute a move command");
        walkIssued_ = true;
        return;
    }
    const size_t fixes = navigator_->result().estimates.size();
    const auto seen = codesInBody(lookWithHead(req.head_yaw), req.head_yaw);
    navigator_->lookResult(seen, backend_->time());
    if (navigator_->result().estimates.size() > fixes)
        ++corrections_;
    markerPose_ = navigator_->estimate();
    if (markerPose_ && startDistance_ == 0.0)
        startDistance_ = (markerPose_->t - navigator_->destination()).norm();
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
    const auto& nav = config_.nav;
    // Detections whose processing time has elapsed correct the pose at their exposure time.
    while (!pending_.empty() && pending_.front().ready <= now + 1e-9) {
        PendingImage img = std::move(pending_.front());
        pending_.pop_front();
        const DetectionResult det =
            detectLight(img.image, backend_->camera(), config_.builder.detector);
        const auto then = estimator_.poseAt(img.t);
        if (!then)
            continue;
        const double since = travelled_ - fixTravelled_;
        const Gate gate = correctionGate(nav.gate, since);
        NavTraceEvent ev{
            img.t,         "", map_->lights[img.light].id, "", *then, std::nullopt, since,
            gate.distance, ""};
        if (!det.light && !det.partial) {
            if (det.edge) {
                // A tube cut short by the frame: too little for its axis, but it says which way
                // the robot drifted. Pulling the position part way there brings the tube into
                // full view in the next frames, where a whole fix follows.
                const LightMatch m =
                    matchEdge(det.edge->centroid_px, *then, *map_, executor_->candidates(),
                              backend_->camera(), {gate.distance + nav.gate.partial_along, kPi});
                if (m.record && m.verdict == MatchVerdict::Accepted) {
                    estimator_.fuse(img.t, m.measured, nav.gate.edge_gain, 0.0);
                    executor_->markSighted(*m.record);
                    ev.record = map_->lights[*m.record].id;
                    ev.measured = m.measured;
                    ev.kind = "corrected-edge";
                    trace(std::move(ev));
                    continue;
                }
                if (m.record)
                    ev.reason = std::string("touches the border, ") + toString(m.verdict);
            }
            // No light found (switched off, out of view): carry on with odometry (paper §5).
            ev.kind = "no-light";
            if (ev.reason.empty())
                ev.reason = toString(det.outcome);
            trace(std::move(ev));
            continue;
        }
        const bool partial = !det.light;
        const Gate matchGate =
            partial ? Gate{gate.distance + nav.gate.partial_along, gate.angle} : gate;
        const LightMatch m = matchLight(partial ? *det.partial : *det.light, *then, *map_,
                                        executor_->candidates(), backend_->camera(), matchGate);
        if (m.record)
            ev.record = map_->lights[*m.record].id;
        ev.measured = m.measured;
        if (m.verdict != MatchVerdict::Accepted) {
            ev.kind = "rejected";
            ev.reason = toString(m.verdict);
            if (m.runner_up)
                ev.runner_up = map_->lights[*m.runner_up].id;
            char line[200];
            std::snprintf(line, sizeof line,
                          "light %s seen %.2f m / %.2f rad from the estimate (gate %.2f m / %.2f "
                          "rad, %.1f m since the last fix): %s, ignored",
                          ev.record.c_str(), m.distance, m.angle, gate.distance, gate.angle, since,
                          ev.reason.c_str());
            log("warning", line);
            trace(std::move(ev));
            continue;
        }
        char line[160];
        std::snprintf(line, sizeof line,
                      "light %s: estimate (%.2f, %.2f, %.3f) corrected toward (%.2f, %.2f, %.3f)",
                      ev.record.c_str(), then->x(), then->y(), then->theta, m.measured.x(),
                      m.measured.y(), m.measured.theta);
        log("debug", line);
        if (partial) {
            // Heading and offset across the tube: what drifts fastest. The light stays wanted
            // for a whole view that fixes the position along it too.
            const Pose2 across =
                acrossAxisOnly(*then, m.measured, map_->lights[*m.record].pose.theta);
            estimator_.fuse(img.t, across, nav.position_gain, nav.heading_gain);
            ev.measured = across;
            ev.kind = "corrected-partial";
            // The gate stays as wide as the last whole fix left it: along the tube the error
            // is still that of odometry since then.
            trace(std::move(ev));
            continue;
        }
        estimator_.fuse(img.t, m.measured, nav.position_gain, nav.heading_gain);
        executor_->markFixed(*m.record);
        if (*m.record != img.light)
            executor_->markUsed(img.light);
        fixTravelled_ = travelled_;
        ev.kind = "corrected";
        trace(std::move(ev));
        ++corrections_;
    }
    const double sinceFix = travelled_ - fixTravelled_;
    for (size_t k : executor_->takePassed(estimator_.pose(), sinceFix))
        trace({now, "passed", map_->lights[k].id, "", estimator_.pose(), std::nullopt, sinceFix,
               correctionGate(nav.gate, sinceFix).distance, "left behind without a correction"});
    if (const auto wp = executor_->takeReachedWaypoint())
        events_.push_back(protocol::MissionEvent{activeMission_, protocol::MissionState::Running,
                                                 "", std::int64_t(*wp)});
    if (executor_->state() == MissionState::Done) {
        finishMission("done", "");
        return;
    }
    if (executor_->state() == MissionState::Failed) {
        finishMission("failed", "a jump names a light the map does not hold");
        return;
    }
    if (now + 1e-9 >= nextCapture_) {
        if (const auto k = executor_->wantedLight(estimator_.pose(), sinceFix)) {
            nextCapture_ = now + config_.camera_period;
            std::uniform_real_distribution<double> delay(config_.delay_min, config_.delay_max);
            CeilingImage img = backend_->captureCeiling();
            pending_.push_back({img.t, img.t + delay(rng_), *k, std::move(img.image)});
        }
    }
}

void RobotRuntime::finishMission(const std::string& state, const std::string& reason) {
    events_.push_back(protocol::MissionEvent{
        activeMission_,
        protocol::missionStateFromString(state).value_or(protocol::MissionState::Failed), reason,
        std::nullopt});
    log(state == "done" ? "info" : "warning",
        "mission " + activeMission_ + " " + state + (reason.empty() ? "" : ": " + reason));
    // Telemetry's `mission` is null once no mission runs (a finished one read 0 % progress).
    activeMission_.clear();
    executor_.reset();
    pending_.clear();
    navigator_.reset();
    walkIssued_ = false;
    backend_->stopWalk();
    state_ = state == "done" || state == "aborted" ? RobotState::Idle : RobotState::Stopped;
}

CommandResult RobotRuntime::startLearning(const std::string& modality) {
    if (modality != "lights" && modality != "markers")
        return CommandError{"bad-request",
                            "modality \"" + modality + "\" is not supported (lights, markers)"};
    if (modality == "markers" && !backend_->headCamera())
        return CommandError{"unsupported",
                            "markers learning needs a head camera, which this robot lacks"};
    if (state_ != RobotState::Idle && state_ != RobotState::Stopped)
        return CommandError{"bad-state",
                            "cannot start learning while " + std::string(toString(state_))};
    modality_ = modality;
    if (modality == "markers") {
        markerLearning_ = MarkerMap{};
        sweep_.reset();
        tourRunning_ = false;
        state_ = RobotState::Learning;
        log("info", "learning started (markers): put the robot at an observation point and "
                    "send learn.mark");
        return std::nullopt;
    }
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
    if (modality_ == "markers")
        return CommandError{"bad-request", "learn.mark: markers learning names observation points "
                                           "(\"observation_point\"), not crossings"};
    if (label.empty())
        return CommandError{"bad-request", "learn.mark: empty crossing label"};
    if (!builder_->markCrossing(label))
        return CommandError{"bad-state",
                            "no light seen yet: drive under the crossing's light first"};
    return std::nullopt;
}

CommandResult RobotRuntime::markObservationPoint(const std::string& name, std::uint64_t& ticket) {
    if (state_ != RobotState::Learning)
        return CommandError{"bad-state", "not learning"};
    if (modality_ != "markers")
        return CommandError{"bad-request", "learn.mark: lights learning labels crossings "
                                           "(\"crossing\"), not observation points"};
    if (sweep_)
        return CommandError{"bad-state", "a head sweep is already running at observation point " +
                                             sweep_->name()};
    const HeadCameraInfo* head = backend_->headCamera();
    const std::string point =
        name.empty() ? automaticObservationPointName(markerLearning_.local_maps) : name;
    sweep_ = std::make_unique<ObservationSweep>(point, sweepYaws(config_.markers_nav),
                                                config_.images_per_code, config_.code_size,
                                                head->intrinsics, head->height_m);
    ticket = sweepTicket_ = nextTicket_++;
    teleopAt_ = -1e9; // the robot stands still for the sweep
    log("info", "head sweep at observation point " + point);
    return std::nullopt;
}

std::vector<MarkOutcome> RobotRuntime::takeMarkOutcomes() {
    std::vector<MarkOutcome> out;
    out.swap(markOutcomes_);
    return out;
}

CommandResult RobotRuntime::checkCarry() const {
    if (state_ == RobotState::Navigating)
        return CommandError{"bad-state", "cannot carry the robot while it drives"};
    if (state_ == RobotState::Learning && modality_ != "markers")
        return CommandError{"bad-state", "cannot carry the robot while it learns a lights map"};
    if (sweep_)
        return CommandError{"bad-state", "cannot carry the robot during its head sweep"};
    if (backend_->walking())
        return CommandError{"bad-state", "cannot carry the robot while it walks"};
    return std::nullopt;
}

std::string RobotRuntime::mapId() const {
    if (markerMap_)
        return markerMapId_;
    return map_ ? map_->map_id : std::string();
}

CommandResult RobotRuntime::teleop(double v, double w) {
    if (state_ != RobotState::Learning && state_ != RobotState::Idle)
        return CommandError{"bad-state",
                            "teleop is refused while " + std::string(toString(state_))};
    if (sweep_)
        return CommandError{"bad-state", "teleop is refused during the head sweep"};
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
    if (modality_ == "markers") {
        if (sweep_)
            return CommandError{"bad-state", "a head sweep is running at observation point " +
                                                 sweep_->name() +
                                                 ": wait for its learn.mark reply"};
        if (markerLearning_.local_maps.empty()) {
            state_ = RobotState::Idle;
            modality_ = markerMap_ ? "markers" : (map_ ? "lights" : "");
            return CommandError{"learning-failed", "no observation point with a mapped code"};
        }
        markerMap_ = std::move(markerLearning_);
        markerLearning_ = MarkerMap{};
        markerMapId_ = sha256Hex(markerMapToJson(*markerMap_).dump());
        map_.reset(); // one current map: missions and map.get now use the marker map
        missions_.clear();
        markerMissions_.clear();
        markerPose_.reset();
        state_ = RobotState::Idle;
        mapId = markerMapId_;
        size_t codes = 0;
        for (const auto& g : markerMap_->global_maps)
            codes += g.codes.size();
        log("info", "marker map " + mapId.substr(0, 12) +
                        " learned: " + std::to_string(markerMap_->local_maps.size()) +
                        " observation points, " + std::to_string(markerMap_->global_maps.size()) +
                        " global maps, " + std::to_string(codes) + " codes");
        return std::nullopt;
    }
    RobotMap map;
    try {
        map = builder_->finish();
        backend_->labelTruth(map); // simulation only: which world light each record is
    } catch (const std::exception& e) {
        state_ = RobotState::Idle;
        return CommandError{"learning-failed", e.what()};
    }
    if (map.lights.empty()) {
        // A map without a light cannot be navigated: keep the previous one, if any.
        state_ = RobotState::Idle;
        return CommandError{"learning-failed", "no light was recorded during the drive (" +
                                                   std::to_string(map.trajectory.size()) +
                                                   " odometry rows)"};
    }
    setMap(map);
    mapId = map_->map_id;
    log("info", "map " + mapId.substr(0, 12) + " learned: " + std::to_string(map_->lights.size()) +
                    " lights");
    return std::nullopt;
}

void RobotRuntime::setMap(const RobotMap& map) {
    map_ = map;
    modality_ = "lights";
    markerMap_.reset();
    markerMissions_.clear();
    missions_.clear();
    builder_.reset();
    tourRunning_ = false;
    state_ = RobotState::Idle;
}

CommandResult RobotRuntime::setPose(const Pose2& pose) {
    if (state_ == RobotState::Navigating || state_ == RobotState::Learning)
        return CommandError{"bad-state",
                            "cannot set the pose while " + std::string(toString(state_))};
    estimator_.setPose(pose);
    return std::nullopt;
}

CommandResult RobotRuntime::uploadMission(const std::string& missionJson, const std::string& sha256,
                                          std::string& missionId) {
    // The protocol's own check: one place says what a good checksum is.
    if (const auto bad = protocol::verifyMissionUpload(missionJson, sha256))
        return CommandError{bad->code, bad->message};
    Mission m;
    try {
        const auto doc = parseOrderedJsonText(missionJson, "mission_json");
        if (doc.is_object() && doc.value("format", "") == kMarkerMissionFormat)
            return uploadMarkerMission(parseMarkerMission(doc, "mission_json"), missionId);
        m = parseMission(doc, "mission_json");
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

CommandResult RobotRuntime::uploadMarkerMission(const MarkerMission& m, std::string& missionId) {
    if (!markerMap_)
        return CommandError{"no-map", "the robot has no marker map: learn one first"};
    const auto& globals = markerMap_->global_maps;
    const auto g = std::find_if(globals.begin(), globals.end(),
                                [&](const GlobalMap& x) { return x.id == m.global_map; });
    if (g == globals.end()) {
        std::string ids;
        for (const auto& x : globals)
            ids += (ids.empty() ? "" : ", ") + std::to_string(x.id);
        return CommandError{"map-mismatch", "mission_json: /global_map: the marker map has no "
                                            "global map " +
                                                std::to_string(m.global_map) + " (it has " + ids +
                                                ")"};
    }
    missionId = "m" + std::to_string(nextMission_++);
    markerMissions_[missionId] = m;
    return std::nullopt;
}

CommandResult RobotRuntime::startMission(const std::string& missionId) {
    if (const auto mk = markerMissions_.find(missionId); mk != markerMissions_.end()) {
        if (state_ != RobotState::Idle && state_ != RobotState::Stopped)
            return CommandError{"bad-state",
                                "cannot start a mission while " + std::string(toString(state_))};
        for (const auto& g : markerMap_->global_maps)
            if (g.id == mk->second.global_map)
                navMap_ = g;
        activeMission_ = missionId;
        // The humanoid localizes itself with a head sweep first: no start pose is needed.
        navigator_ = std::make_unique<MarkerNavigator>(
            navMap_, std::nullopt, mk->second.destination, config_.markers_nav, backend_->time());
        walkIssued_ = false;
        markerPose_.reset();
        startDistance_ = 0.0;
        corrections_ = 0;
        state_ = RobotState::Navigating;
        events_.push_back(
            protocol::MissionEvent{missionId, protocol::MissionState::Running, "", std::nullopt});
        return std::nullopt;
    }
    const auto it = missions_.find(missionId);
    if (it == missions_.end())
        return CommandError{"unknown-mission", "no mission \"" + missionId + "\""};
    if (state_ != RobotState::Idle && state_ != RobotState::Stopped)
        return CommandError{"bad-state",
                            "cannot start a mission while " + std::string(toString(state_))};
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
    NavParams nav = config_.nav;
    // Half the camera's view at the ceiling, a little inside the frame's border.
    const CameraIntrinsics& cam = backend_->camera();
    nav.footprint_ahead = 0.9 * cam.cy * map_->metres_per_pixel;
    nav.footprint_side = 0.9 * cam.cx * map_->metres_per_pixel;
    executor_ = std::make_unique<MissionExecutor>(it->second, *map_, nav);
    pending_.clear();
    corrections_ = 0;
    navTrace_.clear();
    fixTravelled_ = travelled_; // the operator just told the robot where it stands
    nextCapture_ = backend_->time();
    state_ = RobotState::Navigating;
    events_.push_back(
        protocol::MissionEvent{missionId, protocol::MissionState::Running, "", std::nullopt});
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
    if (executor_ || navigator_)
        finishMission("aborted", "emergency stop");
    backend_->stopWalk();
    if (sweep_) {
        markOutcomes_.push_back({sweepTicket_,
                                 CommandError{"bad-state", "emergency stop: the head sweep at " +
                                                               sweep_->name() + " was abandoned"},
                                 {}});
        sweep_.reset();
    }
    tourRunning_ = false;
    teleopAt_ = -1e9;
    if (state_ == RobotState::Learning) {
        builder_.reset();
        markerLearning_ = MarkerMap{};
        modality_ = markerMap_ ? "markers" : (map_ ? "lights" : "");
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
    if (modality_ == "markers") {
        // Marker maps have no odometry frame: the pose is the last fix carried by the moves
        // since (in the mission's global map), the origin before any fix.
        t.pose = markerPose_.value_or(Pose2());
        if (navigator_) {
            t.step = static_cast<size_t>(navigator_->result().moves);
            if (markerPose_) {
                const double d = (markerPose_->t - navigator_->destination()).norm();
                const double d0 = std::max(startDistance_, d);
                t.progress = d0 > 0 ? std::clamp(1.0 - d / d0, 0.0, 1.0) : 1.0;
            }
        }
    }
    t.corrections = corrections_;
    t.truth_pose = backend_->truePose();
    // Against the map being navigated; while learning the map is the estimate itself.
    if (map_ && state_ != RobotState::Learning && modality_ != "markers")
        t.pose_error_m = backend_->localPoseError(t.pose, *map_);
    return t;
}

} // namespace waymark
