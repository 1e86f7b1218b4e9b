#pragma once

#include "geometry/pose2.hpp"
#include "sim/odometry_model.hpp"

#include <algorithm>

namespace waymark {

// A simulated differential-drive robot: the true pose moves exactly as commanded, the odometry
// estimate integrates the encoder readings of the odometry model.
class DiffDriveRobot {
  public:
    DiffDriveRobot(const RobotSpec& spec, const Pose2& start, unsigned seed);

    // Advances time by dt seconds at linear speed v (m/s) and angular speed w (rad/s).
    void step(double v, double w, double dt);

    const Pose2& truePose() const { return truth_; }
    const Pose2& odometryPose() const { return odom_; }
    // Resets the odometry estimate (as an operator telling the robot where it is).
    void setOdometryPose(const Pose2& p) { odom_ = p; }
    // Puts the true pose somewhere else (a humanoid's move, a robot carried); odometry unchanged.
    void setTruePose(const Pose2& p) { truth_ = p; }
    double time() const { return time_; }
    // Moves the clock forward to t without moving (a robot carried while time passes).
    void advanceClock(double t) { time_ = std::max(time_, t); }
    // Returns the true distance travelled by the robot centre, metres.
    double distanceTravelled() const { return distance_; }

  private:
    RobotSpec spec_;
    OdometryModel odometry_;
    Pose2 truth_, odom_;
    double time_ = 0.0, distance_ = 0.0;
};

// Returns `p` moved by wheel travels (left, right) on a robot of the given wheel base,
// integrating the arc exactly.
Pose2 integrateWheels(const Pose2& p, double left, double right, double wheelBase);

} // namespace waymark
