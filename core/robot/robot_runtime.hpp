#pragma once

#include "protocol/messages.hpp"

#include "lights/robot_map_builder.hpp"
#include "markers/code_detector.hpp"
#include "markers/marker_map.hpp"
#include "markers/marker_mission.hpp"
#include "markers/marker_navigation.hpp"
#include "markers/observation_sweep.hpp"
#include "nav/mission_executor.hpp"
#include "nav/nav_trace.hpp"
#include "nav/pose_estimator.hpp"
#include "robot/robot_backend.hpp"
#include "route/route.hpp"

#include <nlohmann/json.hpp>

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>

namespace waymark {

// The robot's state is the one the wire carries (protocol/messages.hpp): one enum, one
// spelling ("idle", "learning", "navigating", "paused", "stopped").
using protocol::RobotState;

struct RuntimeConfig {
    double dt = 0.05;           // control period, s of robot time
    double camera_period = 0.2; // s between ceiling images
    double delay_min = 0.10;    // image processing delay, s (a real camera pipeline: 100-200 ms)
    double delay_max = 0.20;
    double teleop_timeout = 0.5;  // s without teleop before the robot stops
    double start_tolerance = 1.0; // m: mission.start refuses when the estimate is further away
    unsigned seed = 1;
    NavParams nav;
    RobotMapBuilderParams builder;
    // Markers modality (a humanoid with a head camera).
    MarkerNavParams markers_nav; // move length, head yaw limit, sweep yaws
    int images_per_code = 15;    // images averaged per code at an observation point (paper: 15)
    double code_size = 0.08;     // printed side of the codes, m
    double head_image_s = 0.25;  // robot time to process one head image
    double head_speed = 2.0;     // rad/s, the head's panning speed
    // The detector run on every head image: the robot-frame settings unless a test says otherwise.
    CodeDetectorParams code_detector = CodeDetectorParams::forRobotFrames();
};

// A refused command: a protocol error code (docs/protocol.md) and a message.
struct CommandError {
    std::string code, message;
};
using CommandResult = std::optional<CommandError>; // nothing = accepted

// Something the runtime reports without being asked: a typed `event.*` message, serialised
// by the daemon with protocol::serializeEvent (mission, learn and log events; telemetry is
// asked for with telemetry()).
using RuntimeEvent = protocol::Event;

// The end of a learn.mark head sweep: `ticket` from markObservationPoint, then either an error
// or the reply fields (observation_point, codes, rejected, images, global_maps).
struct MarkOutcome {
    std::uint64_t ticket = 0;
    CommandResult error;
    protocol::LearnMarkReply reply; // when no error: the learn.mark reply
};

// Telemetry snapshot (DESIGN.md §4 event.telemetry).
struct Telemetry {
    double t = 0;
    RobotState state = RobotState::Idle;
    Pose2 pose;
    double v = 0, w = 0;
    std::string mission_id;
    size_t step = 0;
    double progress = 0;
    int corrections = 0;
    std::optional<Pose2> truth_pose;
    std::optional<double> pose_error_m; // simulation only: RobotBackend::localPoseError
};

// The on-robot runtime, Qt-free: the state machine learning / navigating / paused / stopped, one
// control step per tick, map learning, missions accepted whole, navigation with light
// corrections fused retroactively, the teleop watchdog.
class RobotRuntime {
  public:
    RobotRuntime(std::unique_ptr<RobotBackend> backend, RuntimeConfig config = {});

    // Advances the robot by one control period.
    void tick();

    CommandResult startLearning(const std::string& modality);
    CommandResult markCrossing(const std::string& label);
    // Markers learning: starts the head sweep at the robot's position for observation point
    // `name` (automatic "P<n>" when empty). It runs over the next ticks, one image at a time;
    // its result comes from takeMarkOutcomes() under `ticket`.
    CommandResult markObservationPoint(const std::string& name, std::uint64_t& ticket);
    // Returns the sweeps that ended since the last call.
    std::vector<MarkOutcome> takeMarkOutcomes();
    // Whether a person may carry the robot now (sim.place): not while it drives or sweeps, nor
    // while learning lights (the odometry map would break).
    CommandResult checkCarry() const;
    CommandResult teleop(double v, double w);
    CommandResult startTour(const std::vector<std::string>& via);
    // Ends learning; on success `mapId` is the new map's id.
    CommandResult stopLearning(std::string& mapId);
    // Installs a map learned elsewhere (e.g. loaded from a file); missions are cleared.
    void setMap(const RobotMap& map);
    // Sets the pose estimate (the operator telling the robot where it stands); not while moving.
    CommandResult setPose(const Pose2& pose);
    // Verifies and stores a mission (checksum, schema, map id); `missionId` names it.
    CommandResult uploadMission(const std::string& missionJson, const std::string& sha256,
                                std::string& missionId);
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
    const std::optional<RobotMap>& map() const { return map_; }
    // The current marker map (after markers learning), nothing otherwise.
    const std::optional<MarkerMap>& markerMap() const { return markerMap_; }
    // The current map's id (robot map or marker map), empty before any map.
    std::string mapId() const;
    // The modality being learned, or of the current map when not learning; empty: none.
    const std::string& modality() const { return modality_; }
    bool sweeping() const { return sweep_ != nullptr; }
    std::vector<RuntimeEvent> takeEvents();
    RobotBackend& backend() { return *backend_; }
    const Mission* mission(const std::string& id) const;
    int corrections() const { return corrections_; }
    // What the lights navigation did during the current or last mission (capped in length).
    const std::vector<NavTraceEvent>& navTrace() const { return navTrace_; }
    double time() const { return backend_->time(); }
    bool tourRunning() const { return tourRunning_; }

  private:
    struct PendingImage {
        double t, ready;
        size_t light;
        cv::Mat image;
    };
    void log(const std::string& level, const std::string& message);
    void finishMission(const std::string& state, const std::string& reason);
    void tickLearning();
    void tickNavigating();
    void tickMarkerLearning();
    void tickMarkerNavigating();
    // Takes one head image at `yaw`; returns its decoded codes and charges the processing time.
    std::vector<DetectedCode> lookWithHead(double yaw);
    std::vector<CodeInBody> codesInBody(const std::vector<DetectedCode>& codes, double yaw) const;
    bool headBusy() const;
    CommandResult uploadMarkerMission(const MarkerMission& m, std::string& missionId);

    std::unique_ptr<RobotBackend> backend_;
    RuntimeConfig config_;
    RobotState state_ = RobotState::Idle;
    std::optional<RobotMap> map_;
    std::unique_ptr<RobotMapBuilder> builder_;
    bool tourRunning_ = false;
    std::optional<std::string> pendingMark_;
    double teleopV_ = 0, teleopW_ = 0, teleopAt_ = -1e9;
    double nextCapture_ = 0;
    PoseEstimator estimator_;
    std::map<std::string, Mission> missions_;
    int nextMission_ = 1;
    std::string activeMission_;
    std::unique_ptr<MissionExecutor> executor_;
    std::deque<PendingImage> pending_;
    int corrections_ = 0;
    std::vector<NavTraceEvent> navTrace_;
    double travelled_ = 0.0;    // odometry distance driven, m
    double fixTravelled_ = 0.0; // travelled_ at the last correction (or the mission start)
    Pose2 lastOdometry_;
    void trace(NavTraceEvent event);
    double lastV_ = 0, lastW_ = 0;
    std::mt19937 rng_;
    std::vector<RuntimeEvent> events_;
    // Markers modality.
    std::string modality_;               // learning or current map: "lights", "markers" or ""
    std::optional<MarkerMap> markerMap_; // the current marker map
    std::string markerMapId_;
    MarkerMap markerLearning_; // the map being learned
    std::unique_ptr<ObservationSweep> sweep_;
    std::uint64_t sweepTicket_ = 0, nextTicket_ = 1;
    std::vector<MarkOutcome> markOutcomes_;
    double headFreeAt_ = 0.0, headYaw_ = 0.0;
    std::map<std::string, MarkerMission> markerMissions_;
    GlobalMap navMap_; // the global map of the running markers mission (the navigator's)
    std::unique_ptr<MarkerNavigator> navigator_;
    bool walkIssued_ = false;
    double startDistance_ = 0.0;
    std::optional<Pose2> markerPose_; // last fix, carried by the moves since
};

} // namespace waymark
