#pragma once

#include "base/json_fields.hpp"
#include "geometry/pose2.hpp"
#include "markers/code_detector.hpp"
#include "sim/world.hpp"

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// The markers modality's part of a scenario (docs/formats.md, "Markers scenario").

struct MarkersCameraSpec {
    int width = 1280, height = 960;
    double hfov_deg = 60.9, vfov_deg = 47.6; // the paper's NAO camera
    double height_m = 0.45;                  // camera above the floor, metres
};

// One robot's wear, per move command (paper §IV-A: NAO A, B, C).
struct MarkersWearSpec {
    std::string name;
    double heading_bias = 0.0, heading_sd = 0.0; // radians per move
    double distance_scale = 1.0, distance_sd = 0.0;
};

struct MarkersRobotSpec {
    double move_length = 0.75;      // metres walked after each pose estimate
    bool free_floor = true;         // plan over the free floor the images showed (free_space.hpp)
    bool adapt_move_length = false; // shorten moves by the drift and the room (paper §V)
    double walk_speed = 0.1;        // m/s
    double turn_speed = 0.5;        // rad/s
    double image_ms = 250.0;        // robot time charged per processed image (reproducible runs)
    std::optional<double> head_yaw_limit; // radians; none: the head's mechanical range
    double code_size = 0.08;              // printed side the robot is told, metres
    MarkersCameraSpec camera;
    std::vector<MarkersWearSpec> wear; // in file order; every task runs once per entry
    // The detector run on every head image (not in the file): the robot-frame settings.
    CodeDetectorParams code_detector = CodeDetectorParams::forRobotFrames();
};

struct ObservationPointSpec {
    std::string name;
    Pose2 pose; // where the operator puts the robot (theta optional in the file, default 0)
};

struct MarkersLearnSpec {
    bool automatic = false; // "mode": "auto": the robot explores from `start` by itself
    Pose2 start;            // automatic learning's start pose
    std::vector<ObservationPointSpec> observation_points; // supervised learning's points
    int images_per_code = 15;                             // the paper's 15
};

struct MarkersTask {
    std::string name;
    Pose2 from;         // the robot's true start pose
    Eigen::Vector2d to; // the goal, world coordinates
    int runs_per_robot = 1;
};

struct MarkersSpec {
    MarkersRobotSpec robot;
    MarkersLearnSpec learn;
    std::vector<MarkersTask> tasks;
};

// Parses the markers fields of scenario `root` (`robot`, `learn`, `tasks`) against `world`
// (at least one code). Throws InputError at the first bad field, naming its JSON pointer.
MarkersSpec parseMarkersSpec(const JsonCursor& root, const World& world);

} // namespace waymark
