#include "robot/lights_modality.hpp"

#include "base/input_error.hpp"
#include "nav/light_correction.hpp"
#include "nav/light_localizer.hpp"
#include "protocol/learn_events.hpp"

#include <cstdio>

namespace waymark {

LightsModality::LightsModality(ModalityHost host) : host_(host), rng_(host.config.seed) {}

void LightsModality::trace(NavTraceEvent event) {
    constexpr size_t kMaxTrace = 20000; // a long mission keeps its beginning; the log has the rest
    if (navTrace_.size() < kMaxTrace)
        navTrace_.push_back(std::move(event));
}

void LightsModality::startLearning(std::string_view) {
    builder_ = std::make_unique<RobotMapBuilder>(host_.backend.camera(), host_.config.builder);
    builder_->addOdometry(host_.backend.time(), host_.backend.odometry());
    // The map being learned is in odometry coordinates: so is the pose telemetry reports while
    // learning (a pose.set made for the previous map would put the robot off its new map).
    host_.estimator.setPose(host_.backend.odometry());
    nextCapture_ = host_.backend.time();
    pendingMark_.reset();
    host_.log("info", "learning started");
}

void LightsModality::announceLight(const LiveLightRecord& r) {
    host_.events.push_back(protocol::learnEvent(
        protocol::LearnedLight{r.id, r.t, r.position.x(), r.position.y(), r.crossing}));
}

CommandResult LightsModality::mark(const protocol::LearnMark& request, std::uint64_t& ticket) {
    ticket = 0;
    if (!request.crossing)
        return CommandError{"bad-request", "learn.mark: the lights modality needs \"crossing\" "
                                           "(it labels crossings, not observation points)"};
    if (request.crossing->empty())
        return CommandError{"bad-request", "learn.mark: empty crossing label"};
    if (!builder_->markCrossing(*request.crossing))
        return CommandError{"bad-state",
                            "no light seen yet: drive under the crossing's light first"};
    return std::nullopt;
}

CommandResult LightsModality::checkCarryWhileLearning() const {
    return CommandError{"bad-state", "cannot carry the robot while it learns a lights map"};
}

void LightsModality::tickLearning() {
    RobotBackend& robot = host_.backend;
    builder_->addOdometry(robot.time(), robot.odometry());
    if (robot.time() + 1e-9 >= nextCapture_) {
        nextCapture_ = robot.time() + host_.config.camera_period;
        builder_->addFrame(robot.captureCeiling().image);
        // The operator's label names the light under the robot: apply it after a frame.
        if (pendingMark_) {
            builder_->markCrossing(*pendingMark_);
            pendingMark_.reset();
        }
        for (const LiveLightRecord& r : builder_->takeLiveUpdates())
            announceLight(r);
    }
}

CommandResult LightsModality::stopLearning(std::string& mapId) {
    RobotMap map;
    try {
        map = builder_->finish();
        if (const SimulationFacet* sim = host_.backend.simulation())
            sim->labelTruth(map); // which world light each record is, for evaluation
    } catch (const std::exception& e) {
        builder_.reset();
        return CommandError{"learning-failed", e.what()};
    }
    builder_.reset();
    if (map.lights.empty())
        // A map without a light cannot be navigated: keep the previous one, if any.
        return CommandError{"learning-failed", "no light was recorded during the drive (" +
                                                   std::to_string(map.trajectory.size()) +
                                                   " odometry rows)"};
    setMap(map);
    mapId = map_->map_id;
    host_.log("info", "map " + mapId.substr(0, 12) +
                          " learned: " + std::to_string(map_->lights.size()) + " lights");
    return std::nullopt;
}

void LightsModality::setMap(const RobotMap& map) {
    map_ = map;
    missions_.clear();
    builder_.reset();
}

std::optional<protocol::MapGetReply> LightsModality::mapReply() const {
    if (!map_)
        return std::nullopt;
    return protocol::MapGetReply{robotMapToJson(*map_), nullptr, nullptr};
}

void LightsModality::restoreMap(const protocol::MapGetReply& saved) {
    if (saved.map.is_null())
        throw InputError("saved map", "", "not a robot map (lights)");
    setMap(parseRobotMap(saved.map, "the saved robot map"));
}

void LightsModality::clearMap() {
    map_.reset();
    missions_.clear();
}

const Mission* LightsModality::mission(const std::string& id) const {
    const auto it = missions_.find(id);
    return it == missions_.end() ? nullptr : &it->second;
}

std::optional<nlohmann::ordered_json> LightsModality::missionDocument(const std::string& id) const {
    const auto it = missions_.find(id);
    if (it == missions_.end())
        return std::nullopt;
    return missionToJson(it->second);
}

bool LightsModality::readsMission(const nlohmann::ordered_json& doc) const {
    return doc.is_object() && doc.value("format", "") == kMissionFormat;
}

CommandResult LightsModality::uploadMission(const nlohmann::ordered_json& doc,
                                            const std::string& id) {
    Mission m;
    try {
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
            for (const auto& light : {j->from_light, j->to_light})
                if (!map_->findLight(light))
                    return CommandError{"bad-mission", "mission_json: /steps/" + std::to_string(i) +
                                                           ": unknown light \"" + light + "\""};
    if (m.counts().first == 0)
        return CommandError{"bad-mission", "mission_json: no segment to drive"};
    missions_[id] = std::move(m);
    return std::nullopt;
}

CommandResult LightsModality::startMission(const std::string& id) {
    const Mission& mission = missions_.at(id);
    const SegmentStep* first = nullptr;
    for (const auto& s : mission.steps)
        if ((first = std::get_if<SegmentStep>(&s)))
            break;
    const RuntimeConfig& config = host_.config;
    const double d = (host_.estimator.pose().t - first->from).norm();
    if (d > config.start_tolerance)
        return CommandError{"not-at-start", "the pose estimate is " + std::to_string(d) +
                                                " m from the mission's first point (limit " +
                                                std::to_string(config.start_tolerance) + " m)"};
    activeMission_ = id;
    NavParams nav = config.nav;
    // Half the camera's view at the ceiling, a little inside the frame's border.
    const CameraIntrinsics& cam = host_.backend.camera();
    nav.footprint_ahead = 0.9 * cam.cy * map_->metres_per_pixel;
    nav.footprint_side = 0.9 * cam.cx * map_->metres_per_pixel;
    executor_ = std::make_unique<MissionExecutor>(mission, *map_, nav);
    pending_.clear();
    navTrace_.clear();
    fixTravelled_ = host_.travelled; // the operator just told the robot where it stands
    nextCapture_ = host_.backend.time();
    return std::nullopt;
}

std::pair<double, double> LightsModality::control() {
    const TrackerOutput out = executor_->control(host_.estimator);
    return {out.v, out.w};
}

void LightsModality::useImage(PendingImage img) {
    const auto& nav = host_.config.nav;
    PoseEstimator& estimator = host_.estimator;
    const DetectionResult det =
        detectLight(img.image, host_.backend.camera(), host_.config.builder.detector);
    const auto then = estimator.poseAt(img.t);
    if (!then)
        return;
    const double since = host_.travelled - fixTravelled_;
    const auto anchor = executor_->anchor();
    const double span =
        anchor ? (map_->lights[img.light].pose.t - map_->lights[*anchor].pose.t).norm() : 0.0;
    const Gate gate = correctionGate(nav.gate, since, span);
    NavTraceEvent ev{img.t,
                     "",
                     map_->lights[img.light].id,
                     "",
                     *then,
                     std::nullopt,
                     since,
                     gate.distance,
                     "",
                     gate.angle,
                     anchor ? map_->lights[*anchor].id : ""};
    if (!det.light && !det.partial) {
        // Too little of a light left behind after its fix: its centroid is the frame's, not
        // the tube's, so it says nothing; stop looking at it.
        executor_->markInView(img.light, false);
        if (det.edge && executor_->leaving(img.light)) {
            ev.kind = "no-light";
            ev.reason = "left the view";
            trace(std::move(ev));
            return;
        }
        if (det.edge) {
            // A tube cut short by the frame: too little for its axis, but it says which way
            // the robot drifted. Pulling the position part way there brings the tube into
            // full view in the next frames, where a whole fix follows.
            const LightMatch m =
                matchEdge(det.edge->centroid_px, *then, *map_, executor_->candidates(),
                          host_.backend.camera(), {gate.distance + nav.gate.partial_along, kPi});
            if (m.record && m.verdict == MatchVerdict::Accepted) {
                estimator.fuse(img.t, m.measured, nav.gate.edge_gain, 0.0);
                executor_->markSighted(*m.record);
                ev.record = map_->lights[*m.record].id;
                ev.measured = m.measured;
                ev.kind = "corrected-edge";
                trace(std::move(ev));
                return;
            }
            if (m.record)
                ev.reason = std::string("touches the border, ") + toString(m.verdict);
        }
        // No light found (switched off, out of view): carry on with odometry (paper §5).
        ev.kind = "no-light";
        if (ev.reason.empty())
            ev.reason = toString(det.outcome);
        trace(std::move(ev));
        return;
    }
    const bool partial = !det.light;
    const Gate matchGate =
        partial ? Gate{gate.distance + nav.gate.partial_along, gate.angle} : gate;
    std::vector<std::pair<size_t, Pose2>> landmarks;
    for (size_t k : executor_->candidates())
        landmarks.emplace_back(k, executor_->landmarkPose(k));
    const LightMatch m = matchLandmark(partial ? *det.partial : *det.light, *then, *map_, landmarks,
                                       host_.backend.camera(), matchGate);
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
        host_.log("warning", line);
        trace(std::move(ev));
        return;
    }
    char line[160];
    std::snprintf(line, sizeof line,
                  "light %s: estimate (%.2f, %.2f, %.3f) corrected toward (%.2f, %.2f, %.3f)",
                  ev.record.c_str(), then->x(), then->y(), then->theta, m.measured.x(),
                  m.measured.y(), m.measured.theta);
    host_.log("debug", line);
    if (partial) {
        // Heading and offset across the tube: what drifts fastest. The light stays wanted
        // for a whole view that fixes the position along it too.
        const Pose2 tube = executor_->landmarkPose(*m.record);
        Pose2 across = acrossAxisOnly(*then, m.measured, tube.theta);
        // A tube the estimate puts well inside the frame, seen cut by its border: the
        // estimate is off along the tube. The cut tube's centroid lies nearer the frame's
        // centre than the tube's, so its pose is pulled only part way (edge_gain), toward a
        // whole view (grid at 2 %: the robot stopped 1.46 m short of its goal light, which it
        // saw cut by the frame's front edge, never whole).
        const Eigen::Vector2d rel = then->inverse() * tube.t;
        if (!executor_->leaving(*m.record) &&
            std::abs(rel.x()) < 0.5 * executor_->params().footprint_ahead) {
            const Eigen::Vector2d axis(std::cos(tube.theta), std::sin(tube.theta));
            across.t += nav.gate.edge_gain * axis * axis.dot(m.measured.t - then->t);
            ev.kind = "corrected-partial-along";
        } else {
            ev.kind = "corrected-partial";
        }
        estimator.fuse(img.t, across, nav.position_gain, nav.heading_gain);
        executor_->markInView(*m.record, true);
        ev.measured = across;
        // The gate stays as wide as the last whole fix left it: along the tube the error
        // is still that of odometry since then.
        trace(std::move(ev));
        return;
    }
    estimator.fuse(img.t, m.measured, nav.position_gain, nav.heading_gain);
    executor_->markFixed(*m.record);
    if (*m.record != img.light)
        executor_->markUsed(img.light);
    fixTravelled_ = host_.travelled;
    ev.kind = "corrected";
    trace(std::move(ev));
    ++host_.corrections;
}

std::optional<MissionEnd> LightsModality::tickNavigating() {
    const double now = host_.backend.time();
    const auto& nav = host_.config.nav;
    // Detections whose processing time has elapsed correct the pose at their exposure time.
    while (!pending_.empty() && pending_.front().ready <= now + 1e-9) {
        PendingImage img = std::move(pending_.front());
        pending_.pop_front();
        useImage(std::move(img));
    }
    const Pose2 pose = host_.estimator.pose();
    const double sinceFix = host_.travelled - fixTravelled_;
    for (size_t k : executor_->takePassed(pose, sinceFix))
        trace({now, "passed", map_->lights[k].id, "", pose, std::nullopt, sinceFix,
               correctionGate(nav.gate, sinceFix).distance, "left behind without a correction",
               correctionGate(nav.gate, sinceFix).angle,
               executor_->anchor() ? map_->lights[*executor_->anchor()].id : ""});
    if (const auto wp = executor_->takeReachedWaypoint())
        host_.events.push_back(protocol::MissionEvent{
            activeMission_, protocol::MissionState::Running, "", std::int64_t(*wp)});
    if (executor_->state() == ExecutorState::Done)
        return MissionEnd{protocol::MissionState::Done, ""};
    if (executor_->state() == ExecutorState::Failed)
        return MissionEnd{protocol::MissionState::Failed,
                          "a jump names a light the map does not hold"};
    if (now + 1e-9 >= nextCapture_) {
        if (const auto k = executor_->wantedLight(pose, sinceFix)) {
            nextCapture_ = now + host_.config.camera_period;
            std::uniform_real_distribution<double> delay(host_.config.delay_min,
                                                         host_.config.delay_max);
            CeilingImage img = host_.backend.captureCeiling();
            pending_.push_back({img.t, img.t + delay(rng_), *k, std::move(img.image)});
        }
    }
    return std::nullopt;
}

void LightsModality::endMission() {
    activeMission_.clear();
    executor_.reset();
    pending_.clear();
}

void LightsModality::fillTelemetry(Telemetry& t, bool learning) const {
    if (executor_)
        t.step = executor_->step(), t.progress = executor_->progress();
    // Against the map being navigated; while learning the map is the estimate itself.
    const SimulationFacet* sim = host_.backend.simulation();
    if (sim && map_ && !learning)
        t.pose_error_m = sim->localPoseError(t.pose, *map_);
}

} // namespace waymark
