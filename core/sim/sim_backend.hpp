#pragma once

#include "robot/robot_backend.hpp"
#include "sim/autopilot.hpp"
#include "sim/ceiling_camera.hpp"
#include "sim/depth_camera.hpp"
#include "sim/diff_drive.hpp"
#include "sim/head_camera.hpp"
#include "sim/scenario.hpp"
#include "sim/step_model.hpp"

#include <memory>
#include <set>

namespace waymark {

// The simulated robot of a scenario (a markers scenario's humanoid also has the head camera and
// the step model of one wear entry): differential drive with the scenario's odometry error,
// the rendered ceiling camera, and a simulated operator who drives tours and labels crossings. It
// also keeps the ground truth that only evaluation reads.
class SimBackend : public RobotBackend, public SimulationFacet {
  public:
    // `wear` indexes the markers robot's wear entries (the humanoid's step model); `seed` seeds
    // every noise source of this robot.
    SimBackend(const Scenario& scenario, unsigned seed, CeilingCameraSpec camera = {},
               size_t wear = 0);

    void drive(double v, double w, double dt) override;
    double time() const override { return robot_->time(); }
    Pose2 odometry() const override { return robot_->odometryPose(); }
    CeilingImage captureCeiling() override;
    const CameraIntrinsics& camera() const override { return camera_.spec().intrinsics; }

    // A markers scenario's humanoid: its head camera and moves (step model of its wear entry).
    const HeadCameraInfo* headCamera() const override { return head_ ? &headInfo_ : nullptr; }
    // The humanoid's chest sonars: the nearest wall within 20 degrees of straight ahead.
    std::optional<double> sonarRange() const override;
    HeadImage captureHead(double head_yaw) override;
    bool walk(double turn, double distance) override;
    bool walking() const override { return moving_; }
    void stopWalk() override { moving_ = false; }

    // A topological scenario's wheeled robot: the forward depth camera.
    const CameraIntrinsics* depthCamera() const override {
        return depth_ ? &depthIntrinsics_ : nullptr;
    }
    DepthFrame captureDepth(int firstRow, int rows) override;

    SimulationFacet* simulation() override { return this; }
    const SimulationFacet* simulation() const override { return this; }
    Pose2 truePose() const override { return robot_->truePose(); }
    bool startTour(const std::vector<std::string>& via, std::string& error) override;
    std::optional<std::pair<double, double>> tourCommand() override;
    std::optional<std::string> takeTourMark() override;
    void labelTruth(RobotMap& map) const override;
    void forgetTruthBefore(double t) override;
    std::optional<double> localPoseError(const Pose2& estimate, const RobotMap& map) const override;

    // Switches these world lights off (the camera no longer sees them); empty: all lit.
    void setLightsOff(const std::set<std::string>& dark);

    void place(const Pose2& truePose) override;

    // --- Ground truth for evaluation.
    // Returns the true pose at robot time t (the latest drive step not after t).
    Pose2 truePoseAt(double t) const;
    const std::set<std::string>& worldLightsPassed() const { return passed_; }
    double distanceTravelled() const { return robot_->distanceTravelled(); }
    const World& world() const { return scenario_.world; }
    // The true pose at every drive step since start-up (robot time, pose).
    const std::vector<std::pair<double, Pose2>>& trueTrace() const { return truth_; }
    // Whether trueTrace()[i] is where place() carried the robot: the step from i - 1 to i was
    // no walk (a carry through a wall is no wall crossing, nor part of a path).
    bool carriedTo(size_t i) const { return carried_.count(i + forgotten_) > 0; }

  private:
    Scenario scenario_;
    World lit_; // the world as the ceiling camera sees it (faults: lights off)
    std::unique_ptr<DiffDriveRobot> robot_;
    CeilingCamera camera_;
    std::unique_ptr<Autopilot> autopilot_;
    std::set<std::string> crossings_;
    std::optional<std::string> pendingMark_;
    std::vector<std::pair<double, Pose2>> truth_;
    std::set<size_t> carried_; // indices of truth_ that place() appended, counting forgotten
    size_t forgotten_ = 0;     // samples forgetTruthBefore() dropped
    std::set<std::string> passed_;
    // Topological scenarios only.
    std::optional<DepthCameraSpec> depth_;
    CameraIntrinsics depthIntrinsics_;
    std::vector<WallSegment> walls_;
    std::mt19937 depthRng_;
    // Markers scenarios only.
    std::unique_ptr<HeadCameraRenderer> head_;
    HeadCameraInfo headInfo_;
    std::unique_ptr<StepModel> steps_;
    std::uint32_t headFrame_ = 0;
    bool moving_ = false;
    MoveResult move_;
    Pose2 moveFrom_, moveOdometryFrom_;
    double turn_ = 0.0, moveStart_ = 0.0;
};

} // namespace waymark
