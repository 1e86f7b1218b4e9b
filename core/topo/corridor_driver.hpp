#pragma once

#include "geometry/pose2.hpp"
#include "topo/centre_line_controller.hpp"
#include "topo/corridor_classifier.hpp"
#include "topo/corridor_features.hpp"
#include "topo/topo_map.hpp"

#include <deque>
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

  private:
    enum class Phase { Following, Waiting, Turning, Leaving, Looking, Done };
    void arrive(CorridorType type, const Pose2& odometry);
    std::pair<double, double> look(const Pose2& odometry, const CorridorObservation* seen);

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
    // Looking around at a wall reached undecided: 0 = turning left, 1 = turning right, 2 = back.
    int lookStep_ = 0;
    double lookBase_ = 0.0;
    std::optional<int> lookLeft_, lookRight_; // the front feature seen looking each way
};

} // namespace waymark
