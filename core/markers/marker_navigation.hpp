#pragma once

#include "markers/free_space.hpp"
#include "markers/marker_localization.hpp"
#include "markers/marker_map.hpp"
#include "markers/marker_path.hpp"

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace waymark {

struct MarkerNavParams {
    double move_length = 0.75;          // the paper's move command length (m)
    double arrival_tolerance_m = 0.1;   // estimated pose this close to the destination: arrived
    double waypoint_tolerance_m = 0.25; // an observation point this close counts as passed
    // Over the point graph, the first point may be this much farther than the nearest when its
    // way on is shorter (planMarkerPath; 0: the paper's nearest point).
    double first_point_slack_m = 1.0;
    std::optional<double> head_yaw_limit; // |head yaw| at most this (paper §V suggests pi/4)
    double head_yaw_range = 2.0857;       // the head's mechanical range without a limit (NAO)
    double max_view_distance_m = 2.5;     // codes farther are not read (paper §III-A)
    double max_view_angle = kPi / 4;      // nor codes seen more obliquely
    // Head yaws of a relocalization sweep, in order; empty: -range..range in steps of 0.7 rad
    // (under the 1.06 rad field of view, so views overlap), clipped to the limit.
    std::vector<double> sweep_yaws;
    int max_moves = 200;     // the driver gives up after this many move commands
    int max_blind_moves = 2; // moves made on the commanded pose when a sweep finds no code
    // Arrival is confirmed by this many images of the best code from the arrival pose,
    // averaged (one image's pose is off by centimetres); 0: the first fix within the tolerance
    // is arrival.
    int confirm_looks = 4;
    // ... spread over up to this many codes at head yaws this far apart (rad), best first, and
    // solved as one pose over every code they read: one code's face yaw turns the fix by a degree
    // or two, which is centimetres at the code's distance; the positions of codes in different
    // directions hold the heading. 1: the best code alone.
    int confirm_views = 3;
    double confirm_view_separation = 0.5;
    // Within this of the destination, the next move starts from such an average too.
    double approach_average_m = 0.4;
    // An averaged fix within the tolerance but farther than this from the destination: one
    // more step, at most arrival_aim_tries times, so the truth ends within the tolerance.
    double arrival_aim_m = 0.05;
    int arrival_aim_tries = 2;
    // A confirmation made one move after another is fused with that one carried by the move
    // (inverse-variance weights: fix_noise_m for the images, the drift times the move for dead
    // reckoning): averaged fixes of different codes scatter by decimetres where the map holds
    // a code a few centimetres off, and a robot trusting each alone dithers about the goal.
    bool fuse_confirmations = true;
    // Straight to the destination, no observation-point path (a leg known to be free, such as
    // a walked passage or a line along which a code was read).
    bool direct = false;
    // A fix after a move this far (m) from where the move should have ended is checked with a
    // second image of the same view before it is believed: one image's face yaw can be off by
    // degrees, which puts a robot 2 m from the code decimetres away. 0: no check.
    double fix_gate_m = 0.3;
    // A fix from the best code refined by the image's other codes (localizeFromCodes).
    bool refine_fixes = true;
    // Over the free floor the robot's images showed (free_space.hpp), when the navigator has
    // it: the room a walk needs on either side of its line (half the body and a margin).
    double clearance_m = 0.25;
    bool free_floor = true; // plan over the free floor at all (false: the point graph alone)
    // The paper's §V: the move shortened so the drift it brings stays inside the free room
    // beside the line (lateral room / estimated drift), never under min_move_length.
    bool adapt_move_length = false;
    double min_move_length = 0.2;
    double body_radius_m = 0.15; // the lateral room is the clearance less this
    double initial_drift = 0.1;  // drift per metre walked assumed before the first fix
    double fix_noise_m = 0.08;   // a fix's own position error, not counted as drift
};

// The code to look at from a pose, and the head yaw that centres it.
struct CodeToLookAt {
    std::string label;
    double head_yaw = 0.0;
    double cost = 0.0; // codeViewCost
};

enum class MarkerNavActionKind {
    Move,       // turn by `turn`, then walk `distance` straight, then look at `head_yaw`
    Relocalize, // no pose: sweep the head until a mapped code is seen
    Arrived,    // the estimated pose is within the arrival tolerance of the destination
    NoPath,     // no observation-point path joins the robot and the destination
};

struct MarkerNavAction {
    MarkerNavActionKind kind = MarkerNavActionKind::Relocalize;
    double turn = 0.0;                  // rad, counter-clockwise
    double distance = 0.0;              // m, <= move_length
    double head_yaw = 0.0;              // where to look after the move (0 when no code suits)
    std::optional<std::string> look_at; // the code expected at head_yaw
    Pose2 expected_pose;                // the pose after the move if it goes as commanded
    std::optional<MarkerPlan> plan;
};

// Returns the sweep's head yaws for `params` (params.sweep_yaws when given).
std::vector<double> sweepYaws(const MarkerNavParams& params);

// Returns the head yaws of an observation point's sweep: sweepYaws' in one pan from right to
// left with a yaw halfway between each two, so every direction is in two images' views (a
// marginal code that one image misses at its edge is then still found; two-rooms seed 12
// split into two maps over one such miss).
std::vector<double> learningSweepYaws(const MarkerNavParams& params);

// Returns every mapped code readable from `pose` (as bestCodeToLookAt), lowest cost first.
std::vector<CodeToLookAt> codesToLookAt(const GlobalMap& map, const Pose2& pose,
                                        const MarkerNavParams& params);

// Returns the head yaws of an arrival confirmation from `pose`: confirm_looks images over the
// confirm_views best codes at head yaws confirm_view_separation apart, in turn; empty when no
// mapped code is readable.
std::vector<double> confirmationYaws(const GlobalMap& map, const Pose2& pose,
                                     const MarkerNavParams& params);

// Returns the best mapped code to look at from `pose`: within the view distance, its face
// turned toward the pose within max_view_angle, reachable within the head yaw limit, lowest
// codeViewCost; nothing when no code qualifies.
std::optional<CodeToLookAt> bestCodeToLookAt(const GlobalMap& map, const Pose2& pose,
                                             const MarkerNavParams& params);

// How the robot's surroundings and its walk are known to the planner, beyond the map.
struct MarkerNavContext {
    const FreeSpace* free = nullptr; // the free floor; none: the observation-point graph alone
    double drift = 0.0;              // estimated drift per metre walked (0: not adapted)
    const std::vector<std::pair<size_t, size_t>>* point_edges = nullptr; // freePointEdges, once
};

// Returns the next navigation step from the current pose estimate (none: relocalize). The plan
// is made afresh on every call (paper §III-D: tolerant to kidnapping): the shortest way over
// the free floor when the context has it and it joins the robot to the destination, else the
// observation-point path. A move heads for the plan's target, at most move_length (shortened
// by the drift for the room beside the line), and names the best code for the pose after it.
MarkerNavAction nextMarkerAction(const GlobalMap& map, const std::optional<Pose2>& pose,
                                 const Eigen::Vector2d& destination, const MarkerNavParams& params,
                                 const MarkerNavContext& context = {});

// The move length for a walk from `from` toward `target` (paper §V): the lateral room along
// the first move_length of the line (clearance less the body) over the drift per metre,
// between min_move_length and move_length; move_length without free floor or drift.
double adaptedMoveLength(const MarkerNavParams& params, const MarkerNavContext& context,
                         const Eigen::Vector2d& from, const Eigen::Vector2d& target);

// Returns the codes the robot sees with its head at `head_yaw` (planar poses in its body frame).
using LookFn = std::function<std::vector<CodeInBody>(double head_yaw)>;
// Executes a move command: turn in place by `turn` rad, then walk `distance` m.
using MoveFn = std::function<void(double turn, double distance)>;
// Returns the robot clock (s), for timestamps.
using ClockFn = std::function<double()>;

struct MarkerPoseEstimate {
    int move = 0;   // moves made before it
    int look = 0;   // look calls made before it (0-based index of the look it came from)
    double t = 0.0; // ClockFn's time, 0 without a clock
    Pose2 pose;
    std::string label; // the code it came from (an arrival's average too); empty for the start
};

struct MarkerNavResult {
    bool reached = false;       // the estimated pose arrived
    bool arrived_blind = false; // ... but on the commanded pose, no code confirmed it
    std::string failure;        // why it stopped otherwise
    std::vector<MarkerPoseEstimate> estimates;
    double estimated_path_m = 0.0; // length of the polyline through the estimates
    double commanded_path_m = 0.0; // sum of the commanded walk distances
    int moves = 0;
    int looks = 0;
    int sweeps = 0; // relocalization sweeps started
    int blind_moves = 0;
    int rechecks = 0;        // fixes checked with a second image (fix_gate_m)
    int fused = 0;           // confirmations fused with the one before (fuse_confirmations)
    double drift = 0.0;      // the drift per metre walked estimated at the end
    bool free_floor = false; // the moves were planned over the free floor
};

// What a MarkerNavigator wants done next.
enum class MarkerNavRequestKind {
    Look,   // take one image with the head at `head_yaw`, then call lookResult()
    Walk,   // execute the move `turn`, `distance`, then call walkDone()
    Done,   // arrived (result().reached)
    Failed, // gave up (result().failure)
};

struct MarkerNavRequest {
    MarkerNavRequestKind kind = MarkerNavRequestKind::Look;
    double head_yaw = 0.0;
    double turn = 0.0, distance = 0.0;
};

// The navigation loop of navigateMarkers as a state machine driven from outside, one look or
// one move at a time (the robot runtime runs it across control ticks): localize (sweeping when
// needed), ask nextMarkerAction, move, look where it says, repeat.
class MarkerNavigator {
  public:
    // Starts navigating `map` toward `destination` (map frame); without a start estimate the
    // first requests are a relocalization sweep. `map` must outlive the navigator; `free`, the
    // free floor of `map` (none: the observation-point graph alone), is kept.
    MarkerNavigator(const GlobalMap& map, const std::optional<Pose2>& start_estimate,
                    const Eigen::Vector2d& destination, const MarkerNavParams& params,
                    double now = 0.0, std::optional<FreeSpace> free = std::nullopt);

    // Returns what to do next (the same request until it is answered).
    const MarkerNavRequest& request() const { return request_; }
    // Answers a Look request with the codes seen; `now` stamps a fix.
    void lookResult(const std::vector<CodeInBody>& seen, double now = 0.0);
    // Answers a Walk request once the move is done.
    void walkDone();

    // Returns the pose estimate: the last fix, carried by the commanded moves since.
    const std::optional<Pose2>& estimate() const { return estimate_; }
    const MarkerNavResult& result() const { return result_; }
    const Eigen::Vector2d& destination() const { return destination_; }

  private:
    enum class Phase {
        Relocalize,
        LookAfterMove,
        SweepAfterMove,
        Recheck,
        Walking,
        Confirm,
        Finished
    };
    // The estimate is within the tolerance: look at the best code confirm_looks times.
    void startConfirm();
    void confirmLook(const std::vector<CodeInBody>& seen, double now);
    void decide();
    // Appends a pose estimate (from the last look) to the result and its path length.
    void record(const Pose2& pose, const std::string& label, double now);
    // The second image of a fix that disagreed with the move (fix_gate_m).
    void recheckLook(const std::vector<CodeInBody>& seen, double now);
    // `fix`, or its code's mirror twin when only the twin lies within fix_gate_m of where the
    // move should have ended.
    std::optional<MarkerFix> nearerTwin(std::optional<MarkerFix> fix,
                                        const std::vector<CodeInBody>& seen) const;
    void accept(const MarkerFix& f, double now);
    void finish(MarkerNavRequestKind kind, const std::string& failure = {});

    const GlobalMap& map_;
    Eigen::Vector2d destination_;
    MarkerNavParams params_;
    std::vector<double> sweep_;
    std::optional<Pose2> estimate_;
    MarkerNavAction action_;
    Phase phase_ = Phase::Relocalize;
    size_t sweepIndex_ = 0;
    int blind_ = 0;
    int aimTries_ = 0; // steps made from within the tolerance toward the aim
    std::optional<FreeSpace> free_;
    std::vector<std::pair<size_t, size_t>> pointEdges_; // freePointEdges of free_, made once
    double drift_ = 0.0; // per metre walked: how far fixes land from where moves should end
    double walkedSinceFix_ = 0.0;
    double driftErr2_ = 0.0, driftWalk2_ = 0.0; // sums of the drift's least squares
    bool confirmed_ = false;              // the estimate is an averaged confirmation, no move since
    std::vector<Pose2> confirmFixes_;     // the confirmation's fixes so far
    std::vector<CodeInBody> confirmSeen_; // every mapped code its images read (one standstill)
    std::vector<double> confirmYaws_;     // confirmationYaws at its start
    int confirmLooks_ = 0;                // the confirmation's images so far
    std::string confirmCode_;             // the code looked at
    std::optional<MarkerFix> suspect_;    // a fix awaiting its second image
    // A confirmed estimate with its variance (m^2) and the move count it holds for.
    struct Belief {
        Pose2 pose;
        double var = 0.0;
        int moves = 0;
    };
    std::optional<Belief> confirmedBelief_; // the last confirmation
    std::optional<Belief> carriedBelief_;   // ... carried through the one move since
    MarkerNavRequest request_;
    MarkerNavResult result_;
};

// Drives the navigation loop: localize (sweeping when needed), ask nextMarkerAction, move,
// look where it says, repeat until arrived, no path, lost (a sweep finds nothing more than
// max_blind_moves times in a row) or max_moves.
MarkerNavResult navigateMarkers(const GlobalMap& map, const std::optional<Pose2>& start_estimate,
                                const Eigen::Vector2d& destination, const MarkerNavParams& params,
                                const LookFn& look, const MoveFn& move, const ClockFn& clock = {},
                                std::optional<FreeSpace> free = std::nullopt);

} // namespace waymark
