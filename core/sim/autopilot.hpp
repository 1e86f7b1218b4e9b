#pragma once

#include "geometry/pose2.hpp"
#include "sim/world.hpp"

#include <optional>
#include <string>
#include <vector>

namespace waymark {

struct AutopilotParams {
    double speed = 0.4;              // cruise speed, m/s
    double max_turn_rate = 0.6;      // rad/s, turning on the spot at nodes
    double heading_gain = 2.0;       // steering gain on heading error
    double lateral_gain = 1.0;       // steering gain on distance to the centre line (1/m)
    double aligned_tolerance = 0.02; // rad: turning on the spot ends below this error
};

// A velocity command.
struct DriveCommand {
    double v = 0.0, w = 0.0;
};

// Drives a walk over corridor nodes along the corridor centre lines, as the operator of a
// learning tour would: at each node it turns on the spot toward the next corridor (turning
// round at dead ends), then follows the centre line to the next node. It steers from the true
// pose because it stands for the person guiding the robot, not for a navigation algorithm.
class Autopilot {
  public:
    Autopilot(const World& world, std::vector<std::string> walk, AutopilotParams params = {});

    // Returns the command for the current true pose; {0, 0} once the walk is done.
    DriveCommand update(const Pose2& truePose);

    bool done() const { return leg_ + 1 >= walk_.size(); }
    // Returns the node reached since the last call, once per arrival (the first node counts as
    // reached at the start).
    std::optional<std::string> takeArrival();
    // Returns the index of the current leg (walk_[leg] -> walk_[leg + 1]).
    size_t leg() const { return leg_; }
    const std::vector<std::string>& walk() const { return walk_; }

  private:
    const World& world_;
    std::vector<std::string> walk_;
    AutopilotParams params_;
    size_t leg_ = 0;
    bool turning_ = true;
    std::optional<std::string> arrival_;
};

// Returns the pose at the first node of a walk, facing the second.
Pose2 walkStartPose(const World& world, const std::vector<std::string>& walk);

} // namespace waymark
