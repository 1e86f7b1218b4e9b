#pragma once

#include "camera/camera_model.hpp"
#include "geometry/pose2.hpp"
#include "lights/robot_map.hpp"
#include "topo/depth_frame.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace waymark {

// A ceiling image and the robot-clock time it was exposed at.
struct CeilingImage {
    double t = 0.0;
    cv::Mat image;
};

// A head camera image (markers modality), the head yaw it was taken at and its robot time.
struct HeadImage {
    double t = 0.0;
    double head_yaw = 0.0; // radians, positive left of the body's heading
    cv::Mat image;         // 8-bit grey
};

// A humanoid's head camera: its calibration and the height of its optical centre.
struct HeadCameraInfo {
    CameraIntrinsics intrinsics;
    double height_m = 0.45;
};

// What only a simulated robot has: the true pose, a simulated operator who drives tours and
// labels crossings, a person who carries it, the world's lights as truth. Evaluation and the
// sim.* commands use it; learning and navigation never read the truth through it.
class SimulationFacet {
  public:
    virtual ~SimulationFacet() = default;
    // Returns the true pose, for telemetry's truth_pose and evaluation.
    virtual Pose2 truePose() const = 0;
    // Puts the robot at a true pose (a person carrying it); odometry is unchanged.
    virtual void place(const Pose2& truePose) = 0;
    // Starts the simulated operator driving a walk over corridor nodes; false with a reason
    // when it cannot.
    virtual bool startTour(const std::vector<std::string>& via, std::string& error) = 0;
    // Returns the simulated operator's command while a tour runs, nothing when none runs.
    virtual std::optional<std::pair<double, double>> tourCommand() = 0;
    // Returns a crossing label the simulated operator gives now, if any.
    virtual std::optional<std::string> takeTourMark() = 0;
    // Returns how far the true pose is from where `estimate` puts it on `map` near the robot
    // (sim/local_pose_error.hpp), nothing when unknown.
    virtual std::optional<double> localPoseError(const Pose2& estimate,
                                                 const RobotMap& map) const = 0;
    // Fills each light's `truth` (the world light it came from) in a map just learned.
    virtual void labelTruth(RobotMap& map) const = 0;
    // Forgets the true-pose trace before robot time `t` (the pose at `t` stays known), so a
    // daemon simulating for hours stays bounded; labelTruth() then cannot label older rows.
    virtual void forgetTruthBefore(double t) { (void)t; }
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

    // --- A humanoid with a head camera (markers modality); a robot without one keeps these.
    // Returns the head camera, nothing when the robot has none.
    virtual const HeadCameraInfo* headCamera() const { return nullptr; }
    // Turns the head to `head_yaw` and takes an image (empty when there is no head camera).
    virtual HeadImage captureHead(double head_yaw) { return {time(), head_yaw, {}}; }
    // Starts one move command: turn in place by `turn` rad, then walk `distance` m. The move
    // runs over the following drive() periods (their v, w are ignored); walking() tells when
    // it is over. False when the robot cannot walk such moves.
    virtual bool walk(double turn, double distance) {
        (void)turn, (void)distance;
        return false;
    }
    // Returns whether a move started by walk() is still under way.
    virtual bool walking() const { return false; }
    // Returns the distance (m) to the nearest obstacle in the chest sonars' cone straight ahead
    // (NAO: two sonars, readings 0.25-2.55 m), kSonarMax when nothing is in range; nothing
    // when the robot has no sonar.
    virtual std::optional<double> sonarRange() const { return std::nullopt; }
    static constexpr double kSonarMax = 2.55;
    // Stops a move at once (emergency stop); the robot stays where it is.
    virtual void stopWalk() {}

    // --- A depth camera looking forward (topological modality); a robot without one keeps these.
    // Returns the depth camera's full-image pinhole model, nothing when the robot has none.
    virtual const CameraIntrinsics* depthCamera() const { return nullptr; }
    // Takes a depth image now: rows [firstRow, firstRow + rows) of the full image.
    virtual DepthFrame captureDepth(int firstRow, int rows) {
        (void)firstRow, (void)rows;
        return {};
    }

    // --- Simulation only: the simulator's facet (ground truth, tours, carrying), nullptr on a
    // real robot.
    virtual SimulationFacet* simulation() { return nullptr; }
    virtual const SimulationFacet* simulation() const { return nullptr; }
    // Returns whether this robot is simulated.
    bool simulated() const { return simulation() != nullptr; }
};

} // namespace waymark
