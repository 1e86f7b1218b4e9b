#include "topo/corridor_driver.hpp"

#include "geometry/angles.hpp"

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
        // Inside the junction the walls say little: hold the heading the turn ended on.
        if (driven_ - leaveFrom_ >= leaveLength_) {
            phase_ = Phase::Following;
            classifier_.reset();
            recent_.clear();
            estimateAt_.reset();
        }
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
    if (seen) {
        if (std::isfinite(seen->half_width))
            halfWidth_ = seen->half_width;
        if (seen->junction_distance)
            estimateAt_ = driven_ + *seen->junction_distance;
        const bool far = !junctionAt_ || *junctionAt_ - driven_ > params_.freeze_m;
        if (far) {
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
            phase_ = Phase::Looking;
            lookStep_ = 0;
            lookBase_ = odometry.theta;
            lookLeft_.reset();
            lookRight_.reset();
            return {0.0, 0.0};
        }
    }
    if (identified_ && junctionAt_ && driven_ >= *junctionAt_) {
        arrive(*identified_, odometry);
        return {0.0, 0.0};
    }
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
        ++lookStep_;
        return {0.0, 0.0};
    }
    // Facing the wall again: fuse what the looks said (front is a wall: 0).
    const FeatureVector x{lookLeft_.value_or(-1), 0, lookRight_.value_or(-1)};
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
    if (stopAfter)
        stopAt_ = driven_ + *stopAfter;
    classifier_.reset();
    // Turning back at a dead end leaves no junction behind to drive out of: the corridor ahead
    // is in view at once (a short stub leaves little room to see the junction it came from).
    leaveLength_ = (a == TurnAction::Back && lastType_ == 0) ? 0.0 : params_.leave_m;
}

} // namespace waymark
