#pragma once

#include "lights/robot_map.hpp"
#include "nav/light_correction.hpp"
#include "nav/pose_estimator.hpp"
#include "nav/segment_tracker.hpp"
#include "route/route.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

namespace waymark {

struct NavParams {
    TrackerParams tracker;
    bool corrections = true;         // false: odometry only (the report's baseline)
    double view_ahead = 0.5;         // m: images are processed while the estimate puts a mapped
    double view_side = 0.8;          //    light within this box around the robot (in full view)
    double view_per_m = 0.1;         // m the box grows by per metre driven without a correction
    double view_max = 1.6;           // m: the box's half-size at most
    double footprint_ahead = 1.2;    // m: half the camera's view of the ceiling, ahead and
    double footprint_side = 1.6;     //    aside (set from the camera and the map at start)
    double along_tube_angle = 0.3;   // rad: a tube this close to the robot's heading (modulo
                                     // pi) is watched past the footprint (see markInView)
    double candidate_corridor = 1.5; // m: lights this close to a segment are its landmarks
    double straight_tolerance = 0.6; // rad: a segment whose landmarks' tubes all lie within this
                                     // of its line (modulo pi) runs down one corridor
                                     // (see landmarkPose)
    double position_gain = 0.9;      // fusion gains of the absolute pose from a light
    double heading_gain = 0.9;
    GateParams gate; // how far a measurement may be from the estimate
};

// Where the executor stands on its steps. Not the protocol's MissionState: abort and pause are
// the runtime's, which reports the mission's state on the wire.
enum class ExecutorState { Running, Done, Failed };

// Executes a mission's steps on the pose estimate (paper §5): segment tracking, jumps that
// re-attach the estimate from one light record to another, and the choice of when an image is
// worth processing (a mapped light of the current segment is near and not used yet).
class MissionExecutor {
  public:
    MissionExecutor(const Mission& mission, const RobotMap& map, NavParams params = {});

    // Returns the command for this control step, performing jumps on `estimator` as reached.
    TrackerOutput control(PoseEstimator& estimator);
    // Returns the map light an image should look for now, or nothing: a landmark of the current
    // segment, not used yet, inside the view box (grown by `sinceFix` metres of driving without
    // a correction) around the estimate; failing that, the last light fixed or sighted, while
    // inside the camera's footprint (or beyond it while still seen, see markInView()).
    std::optional<size_t> wantedLight(const Pose2& estimate, double sinceFix = 0.0) const;
    // Returns the landmarks the estimate has left behind the view box without a correction
    // (each once): lights missed, dark or rejected.
    std::vector<size_t> takePassed(const Pose2& estimate, double sinceFix);
    // The current segment's landmarks (records a detection may be matched with).
    const std::vector<size_t>& candidates() const { return candidates_; }
    // Returns the pose a detection of landmark `k` is measured against: on a segment down one
    // corridor (straight()), the record turned about its centre to lie along the segment's
    // line. The learning drive's heading drifted between two records of a straight corridor
    // (0.5 rad over 5 m at 2 %), so a tube's mapped direction and the line to the next record
    // part; steering the line with the tube's heading drove the robot across the corridor,
    // off the next light. Measured against the line, the robot drives down the corridor and
    // arrives under the next record. Elsewhere it is the map's pose.
    Pose2 landmarkPose(size_t k) const;
    // Whether the current segment runs down one corridor from one record to another (see
    // landmarkPose).
    bool straight() const { return straight_; }
    // Records that light `k` was dealt with (it is not looked for again on this pass).
    void markUsed(size_t k) { used_.push_back(k); }
    // Records that light `k` corrected the pose: used, and still wanted while the estimate keeps
    // it in the view box, so that the last fix is taken as the robot leaves it, not as it comes.
    void markFixed(size_t k) {
        markUsed(k);
        tracked_ = k;
        trackedInView_ = true;
        anchor_ = k;
        anchorTheta_ = landmarkPose(k).theta;
    }
    // The record whose chart the estimate is in: the last one that fixed it, the target of
    // the last jump, or the mission's first record; nothing before the first segment starts.
    std::optional<size_t> anchor() const { return anchor_; }
    // Records that light `k` was seen cut by the frame's border: it stays wanted while the
    // estimate keeps it inside the camera's footprint, so that the robot, steered toward it,
    // sees it whole.
    void markSighted(size_t k) { tracked_ = k; }
    // Records whether the last image of the tracked light still showed its axis (a partial
    // view). While it does and the tube lies along the robot's heading, the light stays wanted
    // past the footprint, up to twice it: a tube reaches half its length beyond its centre,
    // and its heading and offset across it keep the robot on the line once it is left behind.
    void markInView(size_t k, bool inView) {
        if (tracked_ == k)
            trackedInView_ = inView;
    }
    // Whether light `k` fixed the pose on this segment and is the one still looked at: an
    // image of it now shows it leaving the view, cut short by the frame.
    bool leaving(size_t k) const {
        return tracked_ == k && std::find(used_.begin(), used_.end(), k) != used_.end();
    }
    // Returns the waypoint index reached since the last call (segments carrying one).
    std::optional<int> takeReachedWaypoint();

    ExecutorState state() const { return state_; }
    size_t step() const { return step_; }
    // Returns the fraction of segment length done, 0..1.
    double progress() const;
    const NavParams& params() const { return params_; }

  private:
    void beginStep(PoseEstimator& estimator);
    // The view box's half-sizes (ahead, side) after `sinceFix` metres without a correction.
    std::pair<double, double> viewBox(double sinceFix) const;

    const Mission& mission_;
    const RobotMap& map_;
    NavParams params_;
    size_t step_ = 0;
    bool stepStarted_ = false;
    std::unique_ptr<SegmentTracker> tracker_;
    std::vector<size_t> candidates_, used_, passed_;
    std::optional<size_t> tracked_; // the light that corrected the pose last on this segment
    bool trackedInView_ = false;    // see markInView()
    std::optional<size_t> anchor_;  // see anchor()
    bool straight_ = false;         // see straight()
    double anchorTheta_ = 0.0;      // the anchor's orientation in the estimate's chart
    double lineTheta_ = 0.0;        // the current segment's direction
    double doneLength_ = 0, totalLength_ = 0, currentAlong_ = 0;
    std::optional<int> reached_;
    ExecutorState state_ = ExecutorState::Running;
};

// Returns the robot-map light whose id is `id`, as an index, or nothing.
std::optional<size_t> findLightIndex(const RobotMap& map, const std::string& id);

} // namespace waymark
