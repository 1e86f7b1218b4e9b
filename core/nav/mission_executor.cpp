#include "nav/mission_executor.hpp"

#include <algorithm>
#include <cmath>

namespace waymark {

std::optional<size_t> findLightIndex(const RobotMap& map, const std::string& id) {
    for (size_t i = 0; i < map.lights.size(); ++i)
        if (map.lights[i].id == id)
            return i;
    return std::nullopt;
}

namespace {

// The rigid motion turning the plane by `angle` about `centre`.
Pose2 turnAbout(const Eigen::Vector2d& centre, double angle) {
    return Pose2(centre - Eigen::Rotation2Dd(angle) * centre, angle);
}

} // namespace

MissionExecutor::MissionExecutor(const Mission& mission, const RobotMap& map, NavParams params)
    : mission_(mission), map_(map), params_(params), totalLength_(mission.length()) {
    if (mission_.steps.empty())
        state_ = ExecutorState::Done;
}

double MissionExecutor::progress() const {
    if (state_ == ExecutorState::Done)
        return 1.0;
    return totalLength_ > 0 ? std::clamp((doneLength_ + currentAlong_) / totalLength_, 0.0, 1.0)
                            : 0.0;
}

std::optional<int> MissionExecutor::takeReachedWaypoint() {
    auto r = reached_;
    reached_.reset();
    return r;
}

void MissionExecutor::beginStep(PoseEstimator& estimator) {
    stepStarted_ = true;
    candidates_.clear();
    used_.clear();
    passed_.clear();
    tracked_.reset();
    trackedInView_ = false;
    straight_ = false;
    const MissionStep& s = mission_.steps[step_];
    if (const auto* jump = std::get_if<JumpStep>(&s)) {
        const auto a = findLightIndex(map_, jump->from_light),
                   b = findLightIndex(map_, jump->to_light);
        if (!a || !b) {
            state_ = ExecutorState::Failed;
            return;
        }
        const Pose2& la = map_.lights[*a].pose;
        const Pose2& lb = map_.lights[*b].pose;
        // A straight segment left the estimate in a's chart turned along its line: back first.
        if (anchor_ == *a)
            estimator.applyTransform(turnAbout(la.t, halfTurnDiff(la.theta, anchorTheta_)));
        // The exact phase when the mission carries it, else the lights' difference modulo pi.
        const double r =
            std::isnan(jump->rotation) ? halfTurnDiff(lb.theta, la.theta) : jump->rotation;
        const Eigen::Vector2d t = lb.t - Eigen::Rotation2Dd(r) * la.t;
        estimator.applyTransform(Pose2(t, r));
        anchor_ = *b;
        anchorTheta_ = lb.theta;
        return;
    }
    const auto& seg = std::get<SegmentStep>(s);
    tracker_ = std::make_unique<SegmentTracker>(seg.from, seg.to, params_.tracker,
                                                seg.waypoint.has_value());
    // The mission names the segment's landmarks (the records its path passes); other records
    // near the line may belong to another pass, in another chart, and would mislead.
    if (!seg.lights.empty()) {
        for (const auto& id : seg.lights)
            if (const auto k = findLightIndex(map_, id))
                candidates_.push_back(*k);
        if (!anchor_ && !candidates_.empty()) {
            anchor_ = candidates_.front(); // the operator put the robot at the first record
            anchorTheta_ = map_.lights[*anchor_].pose.theta;
        }
        const Eigen::Vector2d d = seg.to - seg.from;
        lineTheta_ = std::atan2(d.y(), d.x());
        // Only between two records: a waypoint offset from a record is placed in that
        // record's own chart, which turning it along the line would move.
        straight_ = d.norm() > 0.5 && !candidates_.empty() &&
                    (map_.lights[candidates_.front()].pose.t - seg.from).norm() < 0.5 &&
                    (map_.lights[candidates_.back()].pose.t - seg.to).norm() < 0.5 &&
                    std::all_of(candidates_.begin(), candidates_.end(), [&](size_t k) {
                        return std::abs(halfTurnDiff(map_.lights[k].pose.theta, lineTheta_)) <=
                               params_.straight_tolerance;
                    });
        // The estimate's chart follows the anchor as this segment measures it (see
        // landmarkPose): turned about the robot, so that the line ahead is the corridor.
        if (anchor_) {
            const double theta = landmarkPose(*anchor_).theta;
            const double turn = halfTurnDiff(theta, anchorTheta_);
            estimator.applyTransform(turnAbout(estimator.pose().t, turn));
            anchorTheta_ = theta;
        }
        return;
    }
    const Eigen::Vector2d d = seg.to - seg.from;
    const double len = d.norm();
    for (size_t i = 0; i < map_.lights.size(); ++i) {
        const Eigen::Vector2d rel = map_.lights[i].pose.t - seg.from;
        const double along = len > 0 ? rel.dot(d) / len : 0.0;
        const double lateral =
            len > 0 ? std::abs(d.x() * rel.y() - d.y() * rel.x()) / len : rel.norm();
        if (along > -1.0 && along < len + 1.0 && lateral < params_.candidate_corridor)
            candidates_.push_back(i);
    }
}

TrackerOutput MissionExecutor::control(PoseEstimator& estimator) {
    TrackerOutput out;
    while (state_ == ExecutorState::Running) {
        if (!stepStarted_)
            beginStep(estimator);
        if (state_ != ExecutorState::Running)
            break;
        const MissionStep& s = mission_.steps[step_];
        if (std::holds_alternative<SegmentStep>(s)) {
            out = tracker_->update(estimator.pose());
            currentAlong_ = std::clamp(out.along, 0.0, tracker_->length());
            if (!out.arrived)
                return out;
            doneLength_ += tracker_->length();
            currentAlong_ = 0;
            if (const auto& wp = std::get<SegmentStep>(s).waypoint)
                reached_ = *wp;
        }
        ++step_;
        stepStarted_ = false;
        if (step_ >= mission_.steps.size())
            state_ = ExecutorState::Done;
    }
    return {};
}

Pose2 MissionExecutor::landmarkPose(size_t k) const {
    const Pose2& p = map_.lights[k].pose;
    if (!straight_ || std::find(candidates_.begin(), candidates_.end(), k) == candidates_.end())
        return p;
    return Pose2(p.t, resolveHalfTurn(lineTheta_, p.theta));
}

std::optional<size_t> MissionExecutor::wantedLight(const Pose2& estimate, double sinceFix) const {
    if (!params_.corrections || state_ != ExecutorState::Running)
        return std::nullopt;
    // A mapped light is worth an image when the estimate puts it well inside the camera's view;
    // the further the robot drove on odometry alone, the less the estimate knows where that is.
    const auto [ahead, side] = viewBox(sinceFix);
    std::optional<size_t> best;
    double bestD = 1e18;
    const Pose2 toRobot = estimate.inverse();
    for (size_t k : candidates_) {
        if (std::find(used_.begin(), used_.end(), k) != used_.end())
            continue;
        const Eigen::Vector2d rel = toRobot * map_.lights[k].pose.t;
        if (std::abs(rel.x()) > ahead || std::abs(rel.y()) > side)
            continue;
        if (rel.norm() < bestD)
            bestD = rel.norm(), best = k;
    }
    if (!best && tracked_) {
        const Eigen::Vector2d rel = toRobot * map_.lights[*tracked_].pose.t;
        // Past the footprint only a tube down the robot's way: cut across its axis by the
        // frame's back edge, what is left of it keeps an unbiased axis and offset across it.
        // A tube across the way leaves as a thin strip along the edge, whose centroid is the
        // frame's (seen at 2 %: the robot, turned at a crossing, was pulled 1.9 m off).
        const bool alongWay =
            std::abs(halfTurnDiff(estimate.theta, landmarkPose(*tracked_).theta)) <
            params_.along_tube_angle;
        const double reach = trackedInView_ && alongWay ? 2.0 : 1.0;
        if (std::abs(rel.x()) <= reach * params_.footprint_ahead &&
            std::abs(rel.y()) <= params_.footprint_side)
            best = tracked_;
    }
    return best;
}

std::pair<double, double> MissionExecutor::viewBox(double sinceFix) const {
    const double grow = params_.view_per_m * std::max(0.0, sinceFix);
    return {std::min(params_.view_max, params_.view_ahead + grow),
            std::min(params_.view_max, params_.view_side + grow)};
}

std::vector<size_t> MissionExecutor::takePassed(const Pose2& estimate, double sinceFix) {
    std::vector<size_t> out;
    if (!params_.corrections || state_ != ExecutorState::Running)
        return out;
    const double ahead = viewBox(sinceFix).first;
    const Pose2 toRobot = estimate.inverse();
    for (size_t k : candidates_) {
        if (std::find(used_.begin(), used_.end(), k) != used_.end() ||
            std::find(passed_.begin(), passed_.end(), k) != passed_.end())
            continue;
        const Eigen::Vector2d rel = toRobot * map_.lights[k].pose.t;
        if (rel.x() < -ahead && rel.norm() < 2 * ahead + 1.0) {
            passed_.push_back(k);
            out.push_back(k);
        }
    }
    return out;
}

} // namespace waymark
