#include "topo/corridor_driver.hpp"

#include "geometry/angles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace waymark {

void CorridorDriver::start(const Pose2& odometry, bool midBranch) {
    phase_ = Phase::Following;
    classifier_.reset();
    last_ = odometry;
    driven_ = junctionDriven_ = 0.0;
    firstUnknown_ = midBranch;
    junctionAt_.reset();
    identified_.reset();
    arrival_.reset();
    stopAt_.reset();
    hasSeen_ = false;
    recent_.clear();
    estimateAt_.reset();
    avoid_.reset();
    axis_.reset();
}

std::optional<double> CorridorDriver::junctionAhead() const {
    if (!junctionAt_)
        return std::nullopt;
    return *junctionAt_ - driven_;
}

void CorridorDriver::arrive(CorridorType type, const Pose2& odometry) {
    JunctionArrival a;
    a.type = type;
    lastType_ = type;
    a.length = firstUnknown_ ? std::numeric_limits<double>::quiet_NaN() : driven_ - junctionDriven_;
    a.odometry = odometry;
    firstUnknown_ = false;
    junctionDriven_ = driven_;
    arrival_ = a;
    phase_ = Phase::Waiting;
    junctionAt_.reset();
    identified_.reset();
}

std::pair<double, double> CorridorDriver::step(const Pose2& odometry,
                                               const CorridorObservation* seen) {
    driven_ += (odometry.t - last_.t).norm();
    last_ = odometry;
    if (seen) {
        lastSeen_ = *seen;
        hasSeen_ = true;
    }
    switch (phase_) {
    case Phase::Done:
    case Phase::Waiting:
        return {0.0, 0.0};
    case Phase::Turning: {
        const double err = wrapAngle(targetHeading_ - odometry.theta);
        if (std::abs(err) < 0.02) {
            phase_ = Phase::Leaving;
            leaveFrom_ = driven_;
            return {0.0, 0.0};
        }
        return {0.0, std::copysign(std::min(params_.turn_rate, 2.0 * std::abs(err)), err)};
    }
    case Phase::Leaving: {
        if (stopAt_ && driven_ >= *stopAt_) {
            phase_ = Phase::Done;
            return {0.0, 0.0};
        }
        // An object standing just past the junction is to be driven around from here.
        if (obstacleToAvoid(seen))
            startAvoiding(odometry, *seen);
        // Inside the junction the walls say little: hold the heading the turn ended on.
        if (driven_ - leaveFrom_ >= leaveLength_) {
            phase_ = Phase::Following;
            classifier_.reset();
            recent_.clear();
            estimateAt_.reset();
        }
        if (avoid_)
            return avoidCommand(odometry);
        const double err = wrapAngle(targetHeading_ - odometry.theta);
        return {params_.line.speed, std::clamp(2.0 * err, -0.5, 0.5)};
    }
    case Phase::Looking:
        return look(odometry, seen);
    case Phase::Following:
        break;
    }

    if (stopAt_ && driven_ >= *stopAt_) {
        phase_ = Phase::Done;
        return {0.0, 0.0};
    }
    if (avoid_ && driven_ >= avoid_->until && !avoid_->returning) {
        // Past it: back onto the centre line as briskly, since off centre the near wall is
        // seen too obliquely to return and a junction right after the object goes unread.
        avoid_->returning = true;
        avoid_->lateral = 0.0;
    }
    if (avoid_ && avoid_->returning && (avoidSettled(odometry) || driven_ > avoid_->until + 4.0))
        avoid_.reset();
    if (obstacleToAvoid(seen) &&
        !(junctionAt_ && *junctionAt_ - driven_ < seen->obstacle->distance))
        startAvoiding(odometry, *seen);
    // The line is taken again from the wall on the passing side whenever it is seen (the object
    // stands on the other): odometry's heading drifts by degrees over a few metres of swerving.
    if (avoid_ && seen && !(junctionAt_ && *junctionAt_ - driven_ < params_.freeze_m))
        anchorAvoidance(odometry, *seen);
    // Close to the object it leaves the view and what is left of it misleads the features, until
    // the camera is past it.
    if (avoid_ && driven_ < avoid_->passed &&
        (!seen || !seen->obstacle || seen->obstacle->distance < params_.avoid_blind))
        seen = nullptr;
    if (seen) {
        if (std::isfinite(seen->half_width))
            halfWidth_ = seen->half_width;
        if (seen->junction_distance)
            estimateAt_ = driven_ + *seen->junction_distance;
        const bool far = !junctionAt_ || *junctionAt_ - driven_ > params_.freeze_m;
        if (far) {
            if (seen->left_wall && seen->right_wall && !seen->obstacle)
                corridorHalfWidth_ = 0.5 * (*seen->left_wall + *seen->right_wall);
            if (seen->heading_error && seen->lateral_offset && !seen->obstacle) {
                // Smoothed over frames: one frame's axis is good to a few degrees, and an
                // obstacle line held 4 m long needs better.
                const double a = wrapAngle(odometry.theta - *seen->heading_error);
                axis_ = axis_ ? wrapAngle(*axis_ + 0.2 * wrapAngle(a - *axis_)) : a;
            }
            recent_.push_front(seen->features);
            if (int(recent_.size()) > params_.history)
                recent_.pop_back();
            if (!classifier_.add(seen->features)) {
                // What was identified (a straight corridor, say) is contradicted by what comes
                // into view: start over from the recent observations that agree with it, newest
                // first (eq. 2 is a product, so their order does not matter).
                classifier_.reset();
                for (const FeatureVector& x : recent_) {
                    ProgressiveClassifier trial = classifier_;
                    if (!trial.add(x))
                        break;
                    classifier_ = trial;
                }
                junctionAt_.reset();
            }
            const auto d = classifier_.decided();
            if (d && *d != 2) {
                identified_ = *d;
                if (seen->junction_distance)
                    junctionAt_ = driven_ + *seen->junction_distance;
                else if (estimateAt_ && *estimateAt_ > driven_)
                    junctionAt_ = estimateAt_;
                else if (*d == 0 && seen->front_distance)
                    junctionAt_ = driven_ + *seen->front_distance - halfWidth_;
            } else {
                identified_.reset();
                junctionAt_.reset();
            }
        }
        // A wall right ahead ends the corridor, identified or not (a safety net).
        if (seen->front_distance && *seen->front_distance < params_.emergency_m &&
            !(junctionAt_ && *junctionAt_ > driven_)) {
            if (identified_) {
                arrive(*identified_, odometry);
                return {0.0, 0.0};
            }
            // The sides were never seen clearly (a short stub): turn to face each side and
            // read it as a front, where the paper's front rule is confident close up.
            startLooking(odometry, 0);
            return {0.0, 0.0};
        }
    }
    if (identified_ && junctionAt_ && driven_ >= *junctionAt_) {
        arrive(*identified_, odometry);
        return {0.0, 0.0};
    }
    // At a junction whose type is still open (not a straight corridor, yet two or more types
    // left: a side seen too obliquely, say), read the sides by looking at them.
    if (!identified_ && estimateAt_ && driven_ >= *estimateAt_ && classifier_.observations() > 0 &&
        classifier_.posterior()[2] == 0.0 && !(avoid_ && driven_ < avoid_->until)) {
        startLooking(odometry, -1);
        return {0.0, 0.0};
    }
    if (avoid_)
        return avoidCommand(odometry);
    if (!hasSeen_)
        return {params_.line.speed, 0.0};
    auto cmd = centreLineCommand(lastSeen_, params_.line);
    // Near the junction's centre the side walls end: drive straight on the last heading.
    if (junctionAt_ && *junctionAt_ - driven_ < params_.freeze_m)
        cmd.second = 0.0;
    if (junctionAt_)
        cmd.first = std::min(cmd.first, std::max(0.1, 0.5 * (*junctionAt_ - driven_) + 0.1));
    return cmd;
}

void CorridorDriver::startLooking(const Pose2& odometry, int front) {
    phase_ = Phase::Looking;
    lookStep_ = 0;
    lookBase_ = odometry.theta;
    lookFront_ = front;
    lookLeft_.reset();
    lookRight_.reset();
    avoid_.reset();
}

std::pair<double, double> CorridorDriver::look(const Pose2& odometry,
                                               const CorridorObservation* seen) {
    const double targets[] = {M_PI / 2, -M_PI / 2, 0.0};
    const double target = wrapAngle(lookBase_ + targets[lookStep_]);
    const double err = wrapAngle(target - odometry.theta);
    if (std::abs(err) > 0.03)
        return {0.0, std::copysign(std::min(params_.turn_rate, 2.0 * std::abs(err)), err)};
    if (lookStep_ < 2) {
        if (!seen)
            return {0.0, 0.0}; // wait for a frame taken facing that way
        std::optional<int>& side = lookStep_ == 0 ? lookLeft_ : lookRight_;
        side = seen->features[1];
        // Facing a side from the junction, the front rule may stay unsure (a far wall between
        // its thresholds, an object down the branch): the depth straight ahead still tells a
        // wall a body width away from a branch going on.
        if (*side < 0) {
            if (seen->front_distance && *seen->front_distance < params_.look_wall_m)
                side = 0;
            else if (!seen->front_distance || *seen->front_distance > params_.look_open_m)
                side = 1;
        }
        ++lookStep_;
        return {0.0, 0.0};
    }
    // Facing ahead again: fuse what the looks said (and, at a wall, that the front is one).
    const FeatureVector x{lookLeft_.value_or(-1), lookFront_, lookRight_.value_or(-1)};
    classifier_.add(x); // a conflict restarts the classifier from x alone (eq. 2)
    const auto d = classifier_.decided();
    // Still unsure (the looks saw nothing clearly): take the fewest outlets the posterior allows.
    CorridorType type = classifier_.best();
    if (d)
        type = *d;
    else
        for (CorridorType y : {0, 1, 4, 5})
            if (classifier_.posterior()[size_t(y)] > 0) {
                type = y;
                break;
            }
    phase_ = Phase::Following;
    arrive(type, odometry);
    return {0.0, 0.0};
}

namespace {
// The unit vector to the left of `heading`.
Eigen::Vector2d leftOf(double heading) {
    return {-std::sin(heading), std::cos(heading)};
}
} // namespace

bool CorridorDriver::obstacleToAvoid(const CorridorObservation* seen) const {
    return seen && !avoid_ && seen->obstacle && seen->obstacle->passable &&
           seen->obstacle->distance < params_.avoid_start && seen->heading_error;
}

void CorridorDriver::startAvoiding(const Pose2& odometry, const CorridorObservation& seen) {
    const ObstacleAhead& o = *seen.obstacle;
    Avoidance a;
    a.axis = axis_.value_or(wrapAngle(odometry.theta - *seen.heading_error));
    a.lateral = o.pass_lateral;
    a.half_width = o.half_width;
    a.pass_left = o.pass_lateral > 0.0;
    a.point = odometry.t + (a.lateral - o.camera_lateral) * leftOf(a.axis);
    const double deep = o.depth_seen > 0.1 ? o.depth_seen : 0.6;
    a.face = driven_ + o.distance;
    a.passed = a.face + deep;
    a.until = a.passed + params_.avoid_past;
    avoid_ = a;
}

void CorridorDriver::anchorAvoidance(const Pose2& odometry, const CorridorObservation& seen) {
    Avoidance& a = *avoid_;
    const std::optional<double>& wall = a.pass_left ? seen.left_wall : seen.right_wall;
    if (!seen.heading_error)
        return;
    // The camera's place across the corridor (+ left of the centre line): from both walls once
    // past the object, else from the passing side's alone.
    double lateral = 0.0;
    if (a.returning && seen.lateral_offset)
        lateral = *seen.lateral_offset;
    else if (wall)
        lateral = a.pass_left ? a.half_width - *wall : *wall - a.half_width;
    else
        return;
    a.axis = wrapAngle(a.axis + 0.5 * wrapAngle(odometry.theta - *seen.heading_error - a.axis));
    a.point = odometry.t + (a.lateral - lateral) * leftOf(a.axis);
}

double CorridorDriver::offsetFromLine(const Pose2& odometry) const {
    return (odometry.t - avoid_->point).dot(leftOf(avoid_->axis));
}

bool CorridorDriver::avoidSettled(const Pose2& odometry) const {
    return std::abs(offsetFromLine(odometry)) < 0.08 &&
           std::abs(wrapAngle(odometry.theta - avoid_->axis)) < 0.08;
}

std::pair<double, double> CorridorDriver::avoidCommand(const Pose2& odometry) const {
    const double offset = offsetFromLine(odometry);
    const double heading = wrapAngle(odometry.theta - avoid_->axis);
    const double w = -(params_.avoid_k_offset * offset + params_.avoid_k_heading * heading);
    // Still off the passing line close to the object: slow down, so that the turns take the
    // robot across in the distance left.
    double v = params_.line.speed;
    if (!avoid_->returning && std::abs(offset) > 0.15)
        v *= std::clamp((avoid_->face - driven_) / 1.5, 0.25, 1.0);
    return {v, std::clamp(w, -params_.line.max_turn_rate, params_.line.max_turn_rate)};
}

std::optional<JunctionArrival> CorridorDriver::takeArrival() {
    auto a = arrival_;
    arrival_.reset();
    return a;
}

void CorridorDriver::act(TurnAction a, std::optional<double> stopAfter) {
    const double turn[] = {M_PI / 2, 0.0, -M_PI / 2, M_PI};
    targetHeading_ = wrapAngle(last_.theta + turn[int(a)]);
    phase_ = Phase::Turning;
    stopAt_.reset();
    axis_.reset();
    avoid_.reset();
    if (stopAfter)
        stopAt_ = driven_ + *stopAfter;
    classifier_.reset();
    // Turning back at a dead end leaves no junction behind to drive out of: the corridor ahead
    // is in view at once (a short stub leaves little room to see the junction it came from).
    leaveLength_ = (a == TurnAction::Back && lastType_ == 0) ? 0.0 : params_.leave_m;
}

} // namespace waymark
