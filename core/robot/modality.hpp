#pragma once

#include "nav/pose_estimator.hpp"
#include "robot/robot_backend.hpp"
#include "robot/runtime_types.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace waymark {

// Returns the keys of a modality's mission store (std::map from mission id), for missionIds().
template <class Map> std::vector<std::string> missionKeys(const Map& missions) {
    std::vector<std::string> ids;
    for (const auto& entry : missions)
        ids.push_back(entry.first);
    return ids;
}

// What a modality uses of the runtime that hosts it: the robot, the settings, the shared pose
// estimate, the odometry distance, the mission's correction count and the event stream. The
// runtime owns all of it; a modality keeps only its own maps, learning and navigation.
struct ModalityHost {
    RobotBackend& backend;
    const RuntimeConfig& config;
    PoseEstimator& estimator;
    const double& travelled; // odometry distance driven since start-up, m
    int& corrections;        // fixes in the current mission (telemetry's `corrections`)
    std::vector<RuntimeEvent>& events;

    // Appends an event.log at `level` ("debug", "info", "warning", "error").
    void log(const std::string& level, const std::string& message) const;
};

// One way of learning a map and navigating it (lights, markers, topo, or a new one). The
// runtime selects one by name at learn.start and asks the current map's modality for missions;
// it keeps the state machine, the watchdog, teleop, tours and telemetry's common part. The
// runtime checks the state before each call: a modality is asked to learn only while learning
// and to navigate only while its mission runs.
class Modality {
  public:
    virtual ~Modality() = default;

    // The name learn.start selects it by ("lights", "markers", "topo", ...); unique.
    virtual std::string_view name() const = 0;

    // --- Learning
    // Refuses learning when this robot cannot learn this modality (e.g. it has no head camera).
    virtual CommandResult canLearn() const { return std::nullopt; }
    // The ways this modality learns (learn.start "mode"), the default first: "supervised" (the
    // operator brings the robot to each place), "auto" (it explores by itself).
    virtual std::vector<std::string_view> learnModes() const { return {"supervised"}; }
    // Begins a new map in `mode` (one of learnModes); the current map stays until stopLearning
    // succeeds.
    virtual void startLearning(std::string_view mode) = 0;
    // learn.mark with the fields this modality names. `ticket` stays 0 when the command is done
    // at once; otherwise its outcome comes later from takeMarkOutcomes() under `ticket`.
    virtual CommandResult mark(const protocol::LearnMark& request, std::uint64_t& ticket) = 0;
    // A crossing label the simulated operator's tour gives now.
    virtual void tourMark(const std::string& label) { (void)label; }
    // What keeps the robot standing still while learning (e.g. "the head sweep at P1"),
    // nothing when it may drive.
    virtual std::optional<std::string> holdsStill() const { return std::nullopt; }
    // Refuses carrying the robot (sim.place) during this learning, nothing when it may be.
    virtual CommandResult checkCarryWhileLearning() const { return std::nullopt; }
    // One control period while learning, after the drive.
    virtual void tickLearning() = 0;
    // The drive command (v m/s, w rad/s) for this period when the modality drives itself while
    // learning (exploration); nothing when the operator drives (teleop, tours).
    virtual std::optional<std::pair<double, double>> learningDrive() { return std::nullopt; }
    // Someone carried the robot to another place (sim.place): what it knew of where it is on
    // its map is void.
    virtual void carried() {}
    // Refuses ending the learning now; learning goes on (e.g. a sweep is running).
    virtual CommandResult canStopLearning() const { return std::nullopt; }
    // Ends learning: on success the new map is this modality's current map, named `mapId`. On
    // an error learning is over and the previous map, if any, is kept.
    virtual CommandResult stopLearning(std::string& mapId) = 0;
    // Drops the learning in progress (emergency stop); deferred marks end with an error.
    virtual void abandonLearning() = 0;
    // Returns the deferred marks that ended since the last call.
    virtual std::vector<MarkOutcome> takeMarkOutcomes() { return {}; }

    // --- Map
    // Returns the current map's id, empty when this modality has no map.
    virtual std::string mapId() const = 0;
    // Returns the current map as map.get sends it, nothing when this modality has no map.
    virtual std::optional<protocol::MapGetReply> mapReply() const = 0;
    // Another modality's map became current: drops this one's map and missions.
    virtual void clearMap() = 0;
    // Makes `saved` (what mapReply() returned before a restart) this modality's current map,
    // with the same id and the same map.get bytes. Throws InputError when it is not this
    // modality's map or does not parse; the map held before is then kept.
    virtual void restoreMap(const protocol::MapGetReply& saved);

    // --- Missions
    // Returns whether `doc` claims this modality's mission format.
    virtual bool readsMission(const nlohmann::ordered_json& doc) const = 0;
    // Checks `doc` against this modality's map and stores it as mission `id`; refused whole.
    virtual CommandResult uploadMission(const nlohmann::ordered_json& doc,
                                        const std::string& id) = 0;
    virtual bool hasMission(const std::string& id) const = 0;
    // Forgets stored mission `id` (not the running one: the runtime never asks for that).
    virtual void dropMission(const std::string& id) = 0;
    // Returns the ids of the stored missions, in no particular order.
    virtual std::vector<std::string> missionIds() const { return {}; }
    // Returns stored mission `id` as its file object (what mission.get sends back), nothing
    // when this modality does not store it.
    virtual std::optional<nlohmann::ordered_json> missionDocument(const std::string& id) const {
        (void)id;
        return std::nullopt;
    }
    // Starts stored mission `id` (the runtime has checked the state); refusals change nothing.
    virtual CommandResult startMission(const std::string& id) = 0;
    // Returns the drive command (v m/s, w rad/s) for this period of the running mission.
    virtual std::pair<double, double> control() { return {0.0, 0.0}; }
    // One control period of the running mission; returns how it ended when it did.
    virtual std::optional<MissionEnd> tickNavigating() = 0;
    // The running mission was paused.
    virtual void pauseNavigation() {}
    // The mission ended (done, failed, aborted): drops its navigation state.
    virtual void endMission() = 0;
    // Fills this modality's part of telemetry: pose frame, step, progress, pose error.
    virtual void fillTelemetry(Telemetry& t, bool learning) const = 0;
};

} // namespace waymark
