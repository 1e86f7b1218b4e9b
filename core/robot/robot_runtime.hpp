#pragma once

#include "robot/modality.hpp"
#include "robot/robot_backend.hpp"
#include "robot/runtime_types.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace waymark {

// The on-robot runtime, Qt-free: the state machine learning / navigating / paused / stopped, one
// control step per tick, the teleop watchdog, tours, missions accepted whole and telemetry. What
// a map is and how it is learned and navigated is a modality's (robot/modality.hpp): lights,
// markers and topo, chosen by name at learn.start; missions go to the current map's modality.
class RobotRuntime {
  public:
    RobotRuntime(std::unique_ptr<RobotBackend> backend, RuntimeConfig config = {});
    // The modalities hold references into the runtime (ModalityHost): it stays where it is.
    RobotRuntime(const RobotRuntime&) = delete;
    RobotRuntime& operator=(const RobotRuntime&) = delete;

    // Makes a modality from what the runtime shares with it.
    using ModalityFactory = std::function<std::unique_ptr<Modality>(const ModalityHost&)>;
    // Adds a modality after the built-in ones (a new modality plugs in here); learn.start
    // selects it by its name.
    // Throws std::invalid_argument when the factory makes none or one whose name is taken.
    void addModality(const ModalityFactory& make);

    // A person carried the robot (sim.place): modalities forget where it was on their map.
    void robotCarried();
    // Returns the modality named `name`, nullptr when there is none.
    Modality* findModality(const std::string& name) const;
    // Returns the built-in modality of type M (LightsModality, MarkersModality, TopoModality):
    // its own map, navigation results and traces are asked of it, not of the runtime.
    template <class M> M& modality() const {
        // The name is the type's (M::kName) and names are unique: the cast is exact.
        return static_cast<M&>(*findModality(std::string(M::kName)));
    }
    // Installs a map learned elsewhere (a file, another run) into modality M with M::setMap's
    // arguments, and makes it the current map: what runs on the current map ends first, a
    // running mission is aborted, learning abandoned and every other modality's map dropped.
    template <class M, class... Args> void installMap(Args&&... args) {
        leaveCurrentMap();
        M& m = modality<M>();
        m.setMap(std::forward<Args>(args)...);
        makeCurrent(&m);
    }

    // Advances the robot by one control period.
    void tick();

    // Starts learning a new map of the modality named `modality`.
    CommandResult startLearning(const std::string& modality, const std::string& mode = "");
    // learn.mark: the learning modality reads the field it names (a crossing label for lights,
    // an observation point for markers, whose sweep runs over the next ticks). When accepted,
    // `ticket` is 0 for a command done at once, else its outcome comes from takeMarkOutcomes();
    // a refusal leaves `ticket` as it was.
    CommandResult mark(const protocol::LearnMark& request, std::uint64_t& ticket);
    // Returns the deferred marks (head sweeps) that ended since the last call.
    std::vector<MarkOutcome> takeMarkOutcomes();
    // Whether a person may carry the robot now (sim.place): not while it drives or sweeps, nor
    // while learning lights (the odometry map would break).
    CommandResult checkCarry() const;
    CommandResult teleop(double v, double w);
    CommandResult startTour(const std::vector<std::string>& via);
    // Ends learning; on success `mapId` is the new map's id.
    CommandResult stopLearning(std::string& mapId);
    // Sets the pose estimate (the operator telling the robot where it stands); not while moving.
    CommandResult setPose(const Pose2& pose);
    // Verifies and stores a mission (checksum, schema, map id); `missionId` names it.
    CommandResult uploadMission(const std::string& missionJson, const std::string& sha256,
                                std::string& missionId);
    // mission.get: stored mission `missionId` as the robot serialises it (compact JSON text).
    CommandResult missionText(const std::string& missionId, std::string& text) const;
    CommandResult startMission(const std::string& missionId);
    CommandResult pause();
    CommandResult resume();
    CommandResult abort();
    // Stops everything at once; the state is `stopped` until a new command starts something.
    void estop();
    // The controller's connection dropped: a moving robot stops.
    void controllerLost();

    RobotState state() const { return state_; }
    Telemetry telemetry() const;
    // The current map as map.get sends it (its modality's), nothing before any map.
    std::optional<protocol::MapGetReply> mapReply() const;
    // The current map's id (robot map or marker map), empty before any map.
    std::string mapId() const;
    // The modality being learned, or of the current map when not learning; empty: none.
    std::string modality() const;
    // The modality of the current map (also while another is learned); empty: no map.
    std::string currentModality() const { return current_ ? std::string(current_->name()) : ""; }
    // Whether the robot stands still for a learning step (a head sweep).
    bool sweeping() const;
    std::vector<RuntimeEvent> takeEvents();
    RobotBackend& backend() { return *backend_; }
    int corrections() const { return corrections_; }
    double time() const { return backend_->time(); }
    bool tourRunning() const { return tourRunning_; }

    // --- What a restart keeps (robot/runtime_state.hpp writes and reads it)
    // Counts the changes to what a restart must keep: the current map and its missions.
    std::uint64_t keptRevision() const { return keptRevision_; }
    // Returns the current map's stored mission ids, in the order they were uploaded.
    std::vector<std::string> missionIds() const;
    // The number the next uploaded mission gets ("m<N>").
    int nextMissionNumber() const { return nextMission_; }
    // Makes `saved` (a mapReply() before the restart) modality `name`'s current map, ending
    // what runs. Throws InputError when no modality has that name or it refuses the map.
    void restoreMap(const std::string& name, const protocol::MapGetReply& saved);
    // Stores mission `doc` on the current map again under `id` (a number at least
    // nextMissionNumber() afterwards). Throws InputError when the map refuses it.
    void restoreMission(const std::string& id, const nlohmann::ordered_json& doc);
    // Numbers the next uploaded mission at least `n`, so no id given before a restart returns.
    void restoreNextMissionNumber(int n) { nextMission_ = std::max(nextMission_, n); }

  private:
    void finishMission(const MissionEnd& end);
    // Ends what runs on the current map (mission, learning, tour) before another replaces it.
    void leaveCurrentMap();
    // Makes `m`'s map the current one: every other modality drops its map and missions.
    void makeCurrent(Modality* m);
    // Returns the modality that stores mission `id`, nullptr when none does.
    Modality* missionOwner(const std::string& id) const;

    std::unique_ptr<RobotBackend> backend_;
    RuntimeConfig config_;
    RobotState state_ = RobotState::Idle;
    bool tourRunning_ = false;
    double teleopV_ = 0, teleopW_ = 0, teleopAt_ = -1e9;
    PoseEstimator estimator_;
    int nextMission_ = 1;
    std::uint64_t keptRevision_ = 0;
    std::string activeMission_;
    int corrections_ = 0;
    double travelled_ = 0.0; // odometry distance driven, m
    Pose2 lastOdometry_;
    double lastV_ = 0, lastW_ = 0;
    std::vector<RuntimeEvent> events_;
    ModalityHost host_; // references to the members above, shared with every modality
    // The modalities, in the order their names are listed; lights first, whose mission parser
    // also names what is wrong with a document no modality claims.
    std::vector<std::unique_ptr<Modality>> modalities_;
    Modality* learning_ = nullptr; // the modality being learned, while learning
    Modality* current_ = nullptr;  // the modality of the current map
    Modality* active_ = nullptr;   // the modality of the running or paused mission
};

} // namespace waymark
