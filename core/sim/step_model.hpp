#pragma once

#include "geometry/pose2.hpp"

#include <cstdint>
#include <random>

namespace waymark {

// How a particular humanoid's walking departs from its commands (scenario `robot.wear`). Per
// move: the heading after the move's turn is off by heading_bias + N(0, heading_sd) radians,
// and the distance walked is the commanded one times distance_scale + N(0, distance_sd).
struct RobotWear {
    double heading_bias = 0.0;   // radians per move
    double heading_sd = 0.0;     // radians per move
    double distance_scale = 1.0; // walked / commanded
    double distance_sd = 0.0;    // standard deviation of the scale, per move
};

// One move command: turn in place by `turn` radians (positive left), then walk `distance`
// metres straight ahead (the paper's NAO moves: orient, then walk).
struct MoveCommand {
    double turn = 0.0;
    double distance = 0.0;
};

// Walking and turning speeds, which give a move its duration.
struct Gait {
    double walk_speed = 0.1; // m/s
    double turn_speed = 0.5; // rad/s
};

struct MoveResult {
    Pose2 truth;           // where the robot really is after the move
    Pose2 odometry;        // where it believes it is: the commanded motion, exactly
    double duration_s = 0; // time the move took
};

// Returns the time `cmd` takes at `gait` (turning and walking one after the other).
double moveDuration(const MoveCommand& cmd, const Gait& gait);

// Returns `pose` moved by `cmd` exactly as commanded (turn, then walk along the new heading).
Pose2 applyMove(const Pose2& pose, double turn, double distance);

// A humanoid's step model: true motion with its wear noise from a seeded generator, odometry
// equal to the commanded motion.
class StepModel {
  public:
    // Prepares a robot with this wear and gait; `seed` makes its noise reproducible.
    StepModel(const RobotWear& wear, const Gait& gait, std::uint32_t seed);

    // Returns the true pose, odometry and duration after `cmd` from `truth` and `odometry`.
    MoveResult move(const Pose2& truth, const Pose2& odometry, const MoveCommand& cmd);

    const RobotWear& wear() const { return wear_; }
    const Gait& gait() const { return gait_; }

  private:
    RobotWear wear_;
    Gait gait_;
    std::mt19937 rng_;
};

} // namespace waymark
