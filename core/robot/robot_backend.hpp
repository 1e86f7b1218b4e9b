#pragma once

#include "geometry/pose2.hpp"
#include "lights/robot_map.hpp"
#include "sim/camera_model.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// A ceiling image and the robot-clock time it was exposed at.
struct CeilingImage {
    double t = 0.0;
    cv::Mat image;
};

// What the robot runtime needs from a robot: a way to drive, a clock, odometry and the ceiling
// camera. The simulator implements it; a real robot's driver implements it over its base and
// camera (see docs/robot-backends.md): drive() sends the command and returns after dt of robot
// time, odometry() is the base's integrated wheel odometry, captureCeiling() grabs a frame.
class RobotBackend {
  public:
    virtual ~RobotBackend() = default;

    // Drives at (v m/s, w rad/s) for dt seconds of robot time.
    virtual void drive(double v, double w, double dt) = 0;
    // Returns the robot clock, seconds.
    virtual double time() const = 0;
    // Returns the integrated odometry pose (its own frame; the runtime anchors it).
    virtual Pose2 odometry() const = 0;
    // Takes a ceiling image now.
    virtual CeilingImage captureCeiling() = 0;
    // Returns the ceiling camera's calibration.
    virtual const CameraIntrinsics& camera() const = 0;

    // --- Simulation only (a real robot keeps the defaults).
    virtual bool simulated() const { return false; }
    // Returns the true pose, for telemetry's truth_pose and evaluation.
    virtual std::optional<Pose2> truePose() const { return std::nullopt; }
    // Starts the simulated operator driving a walk over corridor nodes; false with a reason
    // when it cannot.
    virtual bool startTour(const std::vector<std::string>& via, std::string& error) {
        error = "learn.tour needs a simulated robot";
        (void)via;
        return false;
    }
    // Returns the simulated operator's command while a tour runs, nothing when none runs.
    virtual std::optional<std::pair<double, double>> tourCommand() { return std::nullopt; }
    // Returns a crossing label the simulated operator gives now, if any.
    virtual std::optional<std::string> takeTourMark() { return std::nullopt; }
    // Returns how far the true pose is from where `estimate` puts it on `map` near the robot
    // (sim/local_pose_error.hpp), nothing when unknown.
    virtual std::optional<double> localPoseError(const Pose2& estimate, const RobotMap& map) const {
        (void)estimate, (void)map;
        return std::nullopt;
    }
    // Fills each light's `truth` (the world light it came from) in a map just learned.
    virtual void labelTruth(RobotMap& map) const { (void)map; }
};

} // namespace waymark
