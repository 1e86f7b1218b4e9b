#pragma once

#include "geometry/pose2.hpp"

#include <deque>
#include <optional>

namespace waymark {

// The robot's pose estimate in robot-map coordinates: odometry composed with a correction, with
// retroactive fusion of absolute poses that arrive late (paper §5): an absolute pose measured
// from an image taken at time t is fused with the estimate *at t*, and the odometry recorded
// since t is replayed on top.
class PoseEstimator {
  public:
    // `historySeconds`: how far back late measurements may refer.
    explicit PoseEstimator(double historySeconds = 5.0);

    // Records the raw odometry pose at time t (times must not decrease).
    void addOdometry(double t, const Pose2& odometry);
    // Sets the estimate at the latest odometry time (an operator telling the robot its pose).
    void setPose(const Pose2& pose);
    // Applies a jump: the estimate becomes jump * estimate, at all times in the history.
    void applyTransform(const Pose2& jump);
    // Returns the current estimate.
    Pose2 pose() const;
    // Returns the estimate at time t within the history (odometry interpolated), or nothing.
    std::optional<Pose2> poseAt(double t) const;
    // Fuses an absolute pose measured at time t: the estimate at t moves toward it by the gains
    // (1 = replace), then odometry since t is replayed. Returns false when t is out of history.
    bool fuse(double t, const Pose2& measured, double positionGain = 1.0, double headingGain = 1.0);
    double latestTime() const { return history_.empty() ? 0.0 : history_.back().t; }

  private:
    struct Sample {
        double t;
        Pose2 odometry;
    };
    std::optional<Pose2> odometryAt(double t) const;

    double historySeconds_;
    std::deque<Sample> history_;
    Pose2 correction_; // map <- odometry
};

} // namespace waymark
