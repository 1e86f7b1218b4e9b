#include "robot/markers_modality.hpp"

#include "base/input_error.hpp"
#include "base/sha256.hpp"
#include "markers/code_pose.hpp"
#include "markers/head_geometry.hpp"
#include "markers/local_map.hpp"
#include "markers/marker_map_edit.hpp"
#include "markers/marker_map_io.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace waymark {

CommandResult MarkersModality::canLearn() const {
    if (!host_.backend.headCamera())
        return CommandError{"unsupported",
                            "markers learning needs a head camera, which this robot lacks"};
    return std::nullopt;
}

void MarkersModality::startLearning() {
    learning_ = MarkerMap{};
    sweep_.reset();
    host_.log("info", "learning started (markers): put the robot at an observation point and "
                      "send learn.mark");
}

CommandResult MarkersModality::mark(const protocol::LearnMark& request, std::uint64_t& ticket) {
    ticket = 0;
    if (request.crossing && !request.observation_point)
        return CommandError{"bad-request", "learn.mark: markers learning names observation points "
                                           "(\"observation_point\"), not crossings"};
    if (sweep_)
        return CommandError{"bad-state", "a head sweep is already running at observation point " +
                                             sweep_->name()};
    const HeadCameraInfo* head = host_.backend.headCamera();
    const std::string name = request.observation_point.value_or("");
    const std::string point =
        name.empty() ? automaticObservationPointName(learning_.local_maps) : name;
    const RuntimeConfig& config = host_.config;
    sweep_ = std::make_unique<ObservationSweep>(point, sweepYaws(config.markers_nav),
                                                config.images_per_code, config.code_size,
                                                head->intrinsics, head->height_m);
    ticket = sweepTicket_ = nextTicket_++;
    host_.log("info", "head sweep at observation point " + point);
    return std::nullopt;
}

std::optional<std::string> MarkersModality::holdsStill() const {
    if (!sweep_)
        return std::nullopt;
    return "the head sweep at observation point " + sweep_->name();
}

CommandResult MarkersModality::checkCarryWhileLearning() const {
    if (sweep_)
        return CommandError{"bad-state", "cannot carry the robot during its head sweep"};
    return std::nullopt;
}

bool MarkersModality::headBusy() const {
    return host_.backend.time() + 1e-9 < headFreeAt_;
}

std::vector<DetectedCode> MarkersModality::lookWithHead(double yaw) {
    RobotBackend& robot = host_.backend;
    const HeadImage img = robot.captureHead(yaw);
    // The next image waits for this one's processing and for the head to pan.
    headFreeAt_ = robot.time() + host_.config.head_image_s +
                  std::abs(yaw - headYaw_) / std::max(1e-6, host_.config.head_speed);
    headYaw_ = yaw;
    if (img.image.empty())
        return {};
    return detectCodes(img.image, host_.config.code_detector).codes;
}

std::vector<CodeInBody> MarkersModality::codesInBody(const std::vector<DetectedCode>& codes,
                                                     double yaw) const {
    std::vector<CodeInBody> out;
    const HeadCameraInfo* head = host_.backend.headCamera();
    if (!head)
        return out;
    for (const DetectedCode& c : codes)
        if (const auto pose = estimateCodePose(c.corners, host_.config.code_size, head->intrinsics))
            out.push_back({c.label, planarCodeInBody(pose->camera_from_code, yaw, head->height_m)});
    return out;
}

void MarkersModality::tickLearning() {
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
        addLocalMap(learning_, build.map);
    point.images = std::int64_t(sweep_->images());
    point.global_maps = std::int64_t(learning_.global_maps.size());
    host_.events.push_back(protocol::LearnEvent{"observation-point", protocol::toFields(point)});
    host_.log(point.added ? "info" : "warning",
              "observation point " + sweep_->name() + ": " + std::to_string(point.codes.size()) +
                  " codes mapped, " + std::to_string(point.rejected.size()) + " rejected" +
                  (point.added ? "" : " (not added: no code mapped)"));
    outcomes_.push_back({sweepTicket_, std::nullopt, std::move(point)});
    sweep_.reset();
}

CommandResult MarkersModality::canStopLearning() const {
    if (sweep_)
        return CommandError{"bad-state", "a head sweep is running at observation point " +
                                             sweep_->name() + ": wait for its learn.mark reply"};
    return std::nullopt;
}

CommandResult MarkersModality::stopLearning(std::string& mapId) {
    if (learning_.local_maps.empty())
        return CommandError{"learning-failed", "no observation point with a mapped code"};
    setMap(std::exchange(learning_, MarkerMap{}));
    mapId = mapId_;
    size_t codes = 0;
    for (const auto& g : map_->global_maps)
        codes += g.codes.size();
    host_.log("info", "marker map " + mapId.substr(0, 12) +
                          " learned: " + std::to_string(map_->local_maps.size()) +
                          " observation points, " + std::to_string(map_->global_maps.size()) +
                          " global maps, " + std::to_string(codes) + " codes");
    return std::nullopt;
}

void MarkersModality::setMap(MarkerMap map) {
    map_ = std::move(map);
    mapId_ = sha256Hex(markerMapToJson(*map_).dump());
    missions_.clear();
    pose_.reset();
}

std::optional<MarkerNavResult> MarkersModality::navResult() const {
    if (navigator_)
        return navigator_->result();
    return lastResult_;
}

void MarkersModality::abandonLearning() {
    if (sweep_) {
        outcomes_.push_back({sweepTicket_,
                             CommandError{"bad-state", "emergency stop: the head sweep at " +
                                                           sweep_->name() + " was abandoned"},
                             {}});
        sweep_.reset();
    }
    learning_ = MarkerMap{};
}

std::vector<MarkOutcome> MarkersModality::takeMarkOutcomes() {
    std::vector<MarkOutcome> out;
    out.swap(outcomes_);
    return out;
}

void MarkersModality::clearMap() {
    map_.reset();
    missions_.clear();
}

std::optional<nlohmann::ordered_json>
MarkersModality::missionDocument(const std::string& id) const {
    const auto it = missions_.find(id);
    if (it == missions_.end())
        return std::nullopt;
    return markerMissionToJson(it->second);
}

bool MarkersModality::readsMission(const nlohmann::ordered_json& doc) const {
    return doc.is_object() && doc.value("format", "") == kMarkerMissionFormat;
}

CommandResult MarkersModality::uploadMission(const nlohmann::ordered_json& doc,
                                             const std::string& id) {
    MarkerMission m;
    try {
        m = parseMarkerMission(doc, "mission_json");
    } catch (const InputError& e) {
        return CommandError{"bad-mission", e.what()};
    }
    if (!map_)
        return CommandError{"no-map", "the robot has no marker map: learn one first"};
    const auto& globals = map_->global_maps;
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
    missions_[id] = m;
    return std::nullopt;
}

CommandResult MarkersModality::startMission(const std::string& id) {
    const MarkerMission& mission = missions_.at(id);
    for (const auto& g : map_->global_maps)
        if (g.id == mission.global_map)
            navMap_ = g;
    // The humanoid localizes itself with a head sweep first: no start pose is needed.
    navigator_ = std::make_unique<MarkerNavigator>(navMap_, std::nullopt, mission.destination,
                                                   host_.config.markers_nav, host_.backend.time());
    walkIssued_ = false;
    pose_.reset();
    startDistance_ = 0.0;
    return std::nullopt;
}

std::optional<MissionEnd> MarkersModality::tickNavigating() {
    RobotBackend& robot = host_.backend;
    if (robot.walking())
        return std::nullopt;
    if (walkIssued_) {
        walkIssued_ = false;
        navigator_->walkDone();
        pose_ = navigator_->estimate();
    }
    const MarkerNavRequest req = navigator_->request();
    if (req.kind == MarkerNavRequestKind::Done)
        return MissionEnd{protocol::MissionState::Done, ""};
    if (req.kind == MarkerNavRequestKind::Failed)
        return MissionEnd{protocol::MissionState::Failed, navigator_->result().failure};
    if (headBusy())
        return std::nullopt; // the last image is still being processed
    if (req.kind == MarkerNavRequestKind::Walk) {
        if (!robot.walk(req.turn, req.distance))
            return MissionEnd{protocol::MissionState::Failed,
                              "the robot cannot execute a move command"};
        walkIssued_ = true;
        return std::nullopt;
    }
    const size_t fixes = navigator_->result().estimates.size();
    const auto seen = codesInBody(lookWithHead(req.head_yaw), req.head_yaw);
    navigator_->lookResult(seen, robot.time());
    if (navigator_->result().estimates.size() > fixes)
        ++host_.corrections;
    pose_ = navigator_->estimate();
    if (pose_ && startDistance_ == 0.0)
        startDistance_ = (pose_->t - navigator_->destination()).norm();
    return std::nullopt;
}

void MarkersModality::endMission() {
    if (navigator_)
        lastResult_ = navigator_->result();
    navigator_.reset();
    walkIssued_ = false;
}

void MarkersModality::fillTelemetry(Telemetry& t, bool learning) const {
    (void)learning;
    // Marker maps have no odometry frame: the pose is the last fix carried by the moves since
    // (in the mission's global map), the origin before any fix.
    t.pose = pose_.value_or(Pose2());
    if (navigator_) {
        t.step = static_cast<size_t>(navigator_->result().moves);
        if (pose_) {
            const double d = (pose_->t - navigator_->destination()).norm();
            const double d0 = std::max(startDistance_, d);
            t.progress = d0 > 0 ? std::clamp(1.0 - d / d0, 0.0, 1.0) : 1.0;
        }
    }
}

} // namespace waymark
