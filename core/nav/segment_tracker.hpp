#pragma once

#include "geometry/pose2.hpp"

namespace waymark {

struct TrackerParams {
    double speed = 0.4;          // cruise speed, m/s
    double max_turn_rate = 0.6;  // rad/s
    double heading_gain = 2.0;   // 1/s on heading error
    double lateral_gain = 1.0;   // 1/m: how hard the desired heading leans back to the line
    double turn_in_place = 0.35; // rad: larger heading errors at a segment start turn on the spot
    double arrive_tolerance = 0.01; // m of along-track distance left that counts as arrived
    double reverse_speed = 0.1;     // m/s on the final approach to a waypoint (either way)
    double capture_distance = 0.6;  // m before a waypoint where the final approach starts
};

// The velocity command and where the robot stands on the segment.
struct TrackerOutput {
    double v = 0.0, w = 0.0;
    double along = 0.0, lateral = 0.0, remaining = 0.0;
    bool arrived = false;
};

// Follows the straight segment from -> to with the pose estimate (odometry-driven segment
// tracking, paper §5): turns on the spot when badly aligned, else steers the heading toward the
// line, slowing over the last half metre. Stateful only in the initial turn.
class SegmentTracker {
  public:
    // `precise`: the end is a waypoint; the last `capture_distance` aims at the point itself,
    // backing up when a late correction shows it was passed.
    SegmentTracker(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                   TrackerParams params = {}, bool precise = false);

    // Returns the command for the current estimate.
    TrackerOutput update(const Pose2& estimate);

    double length() const { return length_; }

  private:
    Eigen::Vector2d from_, dir_;
    double length_;
    TrackerParams params_;
    bool precise_ = false;
    bool turning_ = true;
};

} // namespace waymark
