#pragma once

#include "geometry/pose2.hpp"
#include "lights/robot_map_builder.hpp"
#include "markers/code_detector.hpp"
#include "markers/marker_explorer.hpp"
#include "markers/marker_navigation.hpp"
#include "nav/mission_executor.hpp"
#include "protocol/messages.hpp"
#include "topo/corridor_driver.hpp"
#include "topo/topo_explorer.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace waymark {

// The robot's state is the one the wire carries (protocol/messages.hpp): one enum, one
// spelling ("idle", "learning", "navigating", "paused", "stopped").
using protocol::RobotState;

// Topological modality (a wheeled robot with a forward depth camera).
struct TopoConfig {
    double depth_period = 0.2;     // s between depth frames
    ObservationParams observation; // depth curve, segmentation and the eight thresholds
    CorridorDriverParams driver;
    ExplorerParams explorer;         // loop closing's observation model, k >= 4, policy seed
    double max_explore_m = 800;      // exploration ends after this odometry distance
    int max_localize_junctions = 40; // a mission fails when the robot is not localised by then
};

struct RuntimeConfig {
    double dt = 0.05;           // control period, s of robot time
    double camera_period = 0.2; // s between ceiling images
    double delay_min = 0.10;    // image processing delay, s (a real camera pipeline: 100-200 ms)
    double delay_max = 0.20;
    double teleop_timeout = 0.5;  // s without teleop before the robot stops
    double start_tolerance = 1.0; // m: mission.start refuses when the estimate is further away
    // Stored missions kept; an upload beyond forgets the oldest but the running one, so that
    // missions sent back to back for hours do not grow the daemon (docs/protocol.md).
    int max_stored_missions = 100;
    unsigned seed = 1;
    NavParams nav;
    RobotMapBuilderParams builder;
    // Markers modality (a humanoid with a head camera).
    MarkerNavParams markers_nav;         // move length, head yaw limit, sweep yaws
    MarkerExploreParams markers_explore; // automatic learning: approach distance, point limit
    int images_per_code = 15;   // images averaged per code at an observation point (paper: 15)
    double code_size = 0.08;    // printed side of the codes, m
    double head_image_s = 0.25; // robot time to process one head image
    double head_speed = 2.0;    // rad/s, the head's panning speed
    // The detector run on every head image: the robot-frame settings unless a test says otherwise.
    CodeDetectorParams code_detector = CodeDetectorParams::forRobotFrames();
    TopoConfig topo;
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
    std::optional<double> pose_error_m;          // simulation only: RobotBackend::localPoseError
    std::optional<protocol::TopoTelemetry> topo; // topological missions: state or belief
};

// How a mission ended: done, failed or aborted, and why (empty when done).
struct MissionEnd {
    protocol::MissionState state = protocol::MissionState::Done;
    std::string reason;
};

} // namespace waymark
