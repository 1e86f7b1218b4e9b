#pragma once

#include "geometry/pose2.hpp"
#include "topo/centre_line_controller.hpp"
#include "topo/corridor_classifier.hpp"
#include "topo/corridor_features.hpp"
#include "topo/topo_map.hpp"

#include <deque>
#include <limits>
#include <optional>
#include <utility>

namespace waymark {

struct CorridorDriverParams {
    CentreLineParams line;
    double turn_rate = 0.8;   // rad/s, turning in place at a junction
    double leave_m = 1.8;     // m driven straight out of a junction before classifying again
    double freeze_m = 2.2;    // m: closer to the junction its outlets leave the view
    double emergency_m = 0.6; // m: a front wall this close ends the corridor whatever it is
    int history = 40;         // recent feature vectors kept to start over from (see step)
    double avoid_start = 6.0; // m: a passable obstacle this close is driven around (once seen,
                              // it is, lest a frame that misses it take it for a wall)
    double avoid_past = 0.5;  // m driven past its far side (as seen, else 0.6 deep) before back
    double avoid_blind = 1.5; // m: closer, the object leaves the view and the features suspend
    double look_wall_m = 2.0, look_open_m = 3.0; // looking at a side: a wall nearer, open farther
    double avoid_k_offset = 2.5, avoid_k_heading = 2.0; // onto the passing line within ~1.6 m
};

// The robot at a junction's centre: the corridor type the classifier settled on and the
// odometry length driven since the last junction (NaN for the first drive).
struct JunctionArrival {
    CorridorType type = 2;
    double length = 0.0;
    Pose2 odometry;
};

// Drives corridors with the depth camera (paper §III and Remark 1): follows the centre line,
// classifies the corridor ahead progressively (eq. 2-4), stops at the centre of the junction
// it identified and reports it, then turns as told; classification is suspended while turning
// and leaving a junction, and reset after. Straight corridors (Y2) are no junctions.
class CorridorDriver {
  public:
    explicit CorridorDriver(CorridorDriverParams params = {}) : params_(params) {}

    // Starts driving from `odometry`; the first length reported will be NaN when `midBranch`.
    void start(const Pose2& odometry, bool midBranch = true);
    // One control period: the odometry pose now and the observation of a frame taken this
    // period (nullptr when none). Returns the drive command (v m/s, w rad/s).
    std::pair<double, double> step(const Pose2& odometry, const CorridorObservation* seen);
    // Returns the junction the robot stopped at since the last call; it waits there for act().
    std::optional<JunctionArrival> takeArrival();
    // Takes action `a` at the junction it waits at; with `stopAfter` it stops that far (m) into
    // the corridor it turns into and is done().
    void act(TurnAction a, std::optional<double> stopAfter = std::nullopt);
    // Stops for good (a mission's end).
    void halt() { phase_ = Phase::Done; }
    bool waiting() const { return phase_ == Phase::Waiting; }
    bool done() const { return phase_ == Phase::Done; }
    const ProgressiveClassifier& classifier() const { return classifier_; }
    // Returns the distance (m) driven since the last junction's centre.
    double sinceJunction() const { return driven_ - junctionDriven_; }
    // Returns where the identified junction is, metres ahead; nothing before one is identified.
    std::optional<double> junctionAhead() const;
    // Returns the corridor's half width as last measured between both walls (NaN before).
    double corridorHalfWidth() const { return corridorHalfWidth_; }
    // True while driving around an obstacle.
    bool avoiding() const { return avoid_.has_value(); }

  private:
    enum class Phase { Following, Waiting, Turning, Leaving, Looking, Done };
    void arrive(CorridorType type, const Pose2& odometry);
    std::pair<double, double> look(const Pose2& odometry, const CorridorObservation* seen);
    // True when `seen` shows a passable obstacle near enough to drive around (none yet).
    bool obstacleToAvoid(const CorridorObservation* seen) const;
    void startAvoiding(const Pose2& odometry, const CorridorObservation& seen);
    void anchorAvoidance(const Pose2& odometry, const CorridorObservation& seen);
    // Returns how far (m, + left) the robot is off the avoidance line.
    double offsetFromLine(const Pose2& odometry) const;
    bool avoidSettled(const Pose2& odometry) const;
    // Turns to look left then right and fuses what the fronts say, `front` for straight ahead.
    void startLooking(const Pose2& odometry, int front);
    std::pair<double, double> avoidCommand(const Pose2& odometry) const;

    // Driving around an obstacle on a line parallel to the corridor axis, in odometry (the
    // object soon leaves the view, and beside it its face would pass for a wall).
    struct Avoidance {
        Eigen::Vector2d point;   // on the line
        double axis = 0.0;       // the corridor axis's heading in odometry
        double lateral = 0.0;    // + left of the centre line
        double half_width = 1.1; // the corridor's, measured before
        bool pass_left = false;
        bool returning = false; // past it, going back to the centre line
        double face = 0.0;      // driven_ where the camera reaches its near face
        double passed = 0.0;    // driven_ where the camera is past the object
        double until = 0.0;     // driven_ where the body is past it too
    };
    std::optional<Avoidance> avoid_;
    std::optional<double> axis_; // the corridor axis's heading in odometry, as last seen

    CorridorDriverParams params_;
    Phase phase_ = Phase::Done;
    ProgressiveClassifier classifier_;
    Pose2 last_;
    double driven_ = 0.0, junctionDriven_ = 0.0;
    bool firstUnknown_ = true;
    std::optional<double> junctionAt_; // driven_ at the identified junction's centre
    std::optional<CorridorType> identified_;
    std::optional<JunctionArrival> arrival_;
    double targetHeading_ = 0.0, leaveFrom_ = 0.0;
    double leaveLength_ = 1.2;     // m to drive straight out of the junction just acted at
    CorridorType lastType_ = 2;    // the junction last arrived at
    std::optional<double> stopAt_; // driven_ where the robot stops (a destination)
    CorridorObservation lastSeen_;
    bool hasSeen_ = false;
    std::deque<FeatureVector> recent_; // newest first, since the last junction
    std::optional<double> estimateAt_; // driven_ at the latest junction centre seen
    double halfWidth_ = 1.2;           // the corridor's last measured half width
    double corridorHalfWidth_ = std::numeric_limits<double>::quiet_NaN(); // both walls, no object
    // Looking around at a wall or a junction reached undecided: 0 = turning left, 1 = turning
    // right, 2 = back to the start heading.
    int lookStep_ = 0;
    double lookBase_ = 0.0;
    std::optional<int> lookLeft_, lookRight_; // the front feature seen looking each way
    int lookFront_ = 0;                       // what straight ahead is taken for
};

} // namespace waymark
