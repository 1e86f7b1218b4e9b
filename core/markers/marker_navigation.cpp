#include "markers/marker_navigation.hpp"

#include "markers/code_visibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace waymark {
namespace {

double yawLimit(const MarkerNavParams& p) {
    return p.head_yaw_limit ? std::min(*p.head_yaw_limit, p.head_yaw_range) : p.head_yaw_range;
}

// Mean position and circular mean heading of `poses` (not empty).
Pose2 meanPose(const std::vector<Pose2>& poses) {
    Eigen::Vector2d t = Eigen::Vector2d::Zero();
    double sx = 0, sy = 0;
    for (const Pose2& p : poses) {
        t += p.t / double(poses.size());
        sx += std::cos(p.theta), sy += std::sin(p.theta);
    }
    return Pose2(t, std::atan2(sy, sx));
}

} // namespace

std::vector<double> sweepYaws(const MarkerNavParams& params) {
    const double limit = yawLimit(params);
    std::vector<double> yaws;
    if (!params.sweep_yaws.empty()) {
        for (double y : params.sweep_yaws)
            yaws.push_back(std::clamp(y, -limit, limit));
        return yaws;
    }
    // Straight ahead first (the likeliest place after a move), then alternately left and right.
    yaws.push_back(0.0);
    const double step = 0.7;
    for (double a = step; a < limit + step; a += step) {
        const double y = std::min(a, limit);
        yaws.push_back(y);
        yaws.push_back(-y);
        if (y >= limit)
            break;
    }
    return yaws;
}

std::vector<double> learningSweepYaws(const MarkerNavParams& params) {
    std::vector<double> yaws = sweepYaws(params);
    std::sort(yaws.begin(), yaws.end());
    yaws.erase(std::unique(yaws.begin(), yaws.end()), yaws.end());
    std::vector<double> dense;
    for (size_t i = 0; i < yaws.size(); ++i) {
        if (i > 0)
            dense.push_back(0.5 * (yaws[i - 1] + yaws[i]));
        dense.push_back(yaws[i]);
    }
    return dense;
}

std::vector<CodeToLookAt> codesToLookAt(const GlobalMap& map, const Pose2& pose,
                                        const MarkerNavParams& params) {
    const double limit = yawLimit(params);
    std::vector<CodeToLookAt> codes;
    for (const auto& [label, code] : map.codes) {
        const Eigen::Vector2d to_code = code.pose.t - pose.t;
        const double d = to_code.norm();
        if (d > params.max_view_distance_m || d == 0)
            continue;
        const double view = codeViewAngle(to_code, code.pose.theta);
        if (std::abs(view) > params.max_view_angle)
            continue;
        const double yaw = angleDiff(std::atan2(to_code.y(), to_code.x()), pose.theta);
        if (std::abs(yaw) > limit)
            continue;
        codes.push_back(CodeToLookAt{label, yaw, codeViewCost(d, view)});
    }
    // Stable: equal costs keep the map's label order, so a plan is the same on every run.
    std::stable_sort(codes.begin(), codes.end(),
                     [](const CodeToLookAt& a, const CodeToLookAt& b) { return a.cost < b.cost; });
    return codes;
}

std::optional<CodeToLookAt> bestCodeToLookAt(const GlobalMap& map, const Pose2& pose,
                                             const MarkerNavParams& params) {
    auto codes = codesToLookAt(map, pose, params);
    if (codes.empty())
        return std::nullopt;
    return codes.front();
}

std::vector<double> confirmationYaws(const GlobalMap& map, const Pose2& pose,
                                     const MarkerNavParams& params) {
    std::vector<double> views;
    for (const CodeToLookAt& c : codesToLookAt(map, pose, params)) {
        if (int(views.size()) >= std::max(1, params.confirm_views))
            break;
        const bool apart = std::all_of(views.begin(), views.end(), [&](double y) {
            return std::abs(y - c.head_yaw) >= params.confirm_view_separation;
        });
        if (apart)
            views.push_back(c.head_yaw);
    }
    std::vector<double> yaws;
    for (int i = 0; i < params.confirm_looks && !views.empty(); ++i)
        yaws.push_back(views[size_t(i) % views.size()]);
    return yaws;
}

double adaptedMoveLength(const MarkerNavParams& params, const MarkerNavContext& context,
                         const Eigen::Vector2d& from, const Eigen::Vector2d& target) {
    if (!params.adapt_move_length || !context.free || context.drift <= 0)
        return params.move_length;
    const Eigen::Vector2d dir = target - from;
    if (dir.norm() == 0)
        return params.move_length;
    const Eigen::Vector2d end = from + dir.normalized() * std::min(params.move_length, dir.norm());
    const double room = segmentClearance(*context.free, from, end) - params.body_radius_m;
    const double lo = std::min(params.min_move_length, params.move_length);
    return std::clamp(room / context.drift, lo, params.move_length);
}

MarkerNavAction nextMarkerAction(const GlobalMap& map, const std::optional<Pose2>& pose,
                                 const Eigen::Vector2d& destination, const MarkerNavParams& params,
                                 const MarkerNavContext& context) {
    MarkerNavAction a;
    if (!pose) {
        a.kind = MarkerNavActionKind::Relocalize;
        return a;
    }
    a.expected_pose = *pose;
    if ((pose->t - destination).norm() <= params.arrival_tolerance_m) {
        a.kind = MarkerNavActionKind::Arrived;
        return a;
    }
    if (params.direct) {
        a.plan = MarkerPlan{};
        a.plan->target = destination;
    } else if (auto way = context.free
                              ? planThroughFreeSpace(*context.free, map, pose->t, destination,
                                                     params.clearance_m, context.point_edges)
                              : std::nullopt) {
        a.plan = MarkerPlan{};
        // A corner already reached (within the waypoint tolerance): the next one, or a fix a few
        // centimetres off would send the robot back to it in tiny moves.
        size_t k = 0;
        while (k + 1 < way->size() && ((*way)[k] - pose->t).norm() <= params.waypoint_tolerance_m)
            ++k;
        way->erase(way->begin(), way->begin() + long(k));
        a.plan->target = way->front();
        a.plan->over_free_floor = true;
        for (const auto& [name, p] : map.observation_points)
            if (p.t == way->front() && way->size() > 1)
                a.plan->target_point = name;
    } else {
        a.plan = planMarkerPath(map, *pose, destination, params.waypoint_tolerance_m,
                                params.first_point_slack_m);
    }
    if (!a.plan) {
        a.kind = MarkerNavActionKind::NoPath;
        return a;
    }
    a.kind = MarkerNavActionKind::Move;
    const Eigen::Vector2d to_target = a.plan->target - pose->t;
    const double remaining = to_target.norm();
    a.turn = remaining > 0 ? angleDiff(std::atan2(to_target.y(), to_target.x()), pose->theta) : 0;
    a.distance = std::min(adaptedMoveLength(params, context, pose->t, a.plan->target), remaining);
    const double heading = wrapAngle(pose->theta + a.turn);
    a.expected_pose = Pose2(
        pose->t + a.distance * Eigen::Vector2d(std::cos(heading), std::sin(heading)), heading);
    if (const auto code = bestCodeToLookAt(map, a.expected_pose, params)) {
        a.head_yaw = code->head_yaw;
        a.look_at = code->label;
    }
    return a;
}

MarkerNavigator::MarkerNavigator(const GlobalMap& map, const std::optional<Pose2>& start_estimate,
                                 const Eigen::Vector2d& destination, const MarkerNavParams& params,
                                 double now, std::optional<FreeSpace> free)
    : map_(map), destination_(destination), params_(params), sweep_(sweepYaws(params)),
      estimate_(start_estimate), free_(std::move(free)), drift_(params.initial_drift),
      driftErr2_(std::pow(params.initial_drift * params.move_length, 2)),
      driftWalk2_(std::pow(params.move_length, 2)) {
    result_.drift = drift_;
    if (free_)
        pointEdges_ = freePointEdges(*free_, map_, params_.clearance_m);
    if (estimate_)
        result_.estimates.push_back({0, -1, now, *estimate_, ""});
    decide();
}

void MarkerNavigator::record(const Pose2& pose, const std::string& label, double now) {
    if (!result_.estimates.empty())
        result_.estimated_path_m += (pose.t - result_.estimates.back().pose.t).norm();
    result_.estimates.push_back({result_.moves, result_.looks - 1, now, pose, label});
}

void MarkerNavigator::accept(const MarkerFix& f, double now) {
    // How far the walks since the last fix carried the robot from where they should have: a
    // running mean per metre (one image's fix is off by centimetres, so one move says little).
    if (estimate_ && walkedSinceFix_ >= 0.1) {
        // The fix's own error (fix_noise_m) taken out: err^2 = noise^2 + (drift * walked)^2.
        // Least squares over every walk so far, err^2 = noise^2 + (drift * walked)^2 with the
        // initial guess as one full move: short walks, where the noise is most of the error,
        // weigh little.
        // A fix farther than the gate is a slip or a misread, not drift.
        const double err = std::min((f.pose.t - estimate_->t).norm(),
                                    params_.fix_gate_m > 0 ? params_.fix_gate_m : 1.0);
        const double noise = params_.fix_noise_m;
        driftErr2_ += std::max(0.0, err * err - noise * noise);
        driftWalk2_ += walkedSinceFix_ * walkedSinceFix_;
        drift_ = std::sqrt(driftErr2_ / driftWalk2_);
        result_.drift = drift_;
    }
    walkedSinceFix_ = 0.0;
    record(f.pose, f.label, now);
    estimate_ = f.pose;
    if (phase_ != Phase::Relocalize)
        blind_ = 0;
    decide();
}

std::optional<MarkerFix> MarkerNavigator::nearerTwin(std::optional<MarkerFix> fix,
                                                     const std::vector<CodeInBody>& seen) const {
    // A fix beyond the gate whose code's mirror twin puts the robot within it: the image chose
    // the wrong solution of the code's planar pose. Its twin turns the fix about the code by
    // twice the view angle (metres at 2 m and 40 deg), and a second image from the same place
    // tends to choose the same, so the recheck alone would confirm the wrong one.
    if (!fix || params_.fix_gate_m <= 0)
        return fix;
    const Eigen::Vector2d expected = action_.expected_pose.t;
    if ((fix->pose.t - expected).norm() <= params_.fix_gate_m)
        return fix;
    const auto twin = mirroredFix(map_, seen, *fix, params_.refine_fixes);
    if (twin && (twin->pose.t - expected).norm() <= params_.fix_gate_m)
        return twin;
    return fix;
}

void MarkerNavigator::recheckLook(const std::vector<CodeInBody>& seen, double now) {
    ++result_.looks;
    ++result_.rechecks;
    const MarkerFix first = *suspect_;
    suspect_.reset();
    phase_ = Phase::LookAfterMove;
    const auto second = nearerTwin(localizeFromCodes(map_, seen, params_.refine_fixes), seen);
    const Eigen::Vector2d expected = action_.expected_pose.t;
    if (second && (second->pose.t - first.pose.t).norm() <= params_.fix_gate_m) {
        // Two images agree: the robot is where they say (slipped, pushed), their mean.
        MarkerFix mean = *second;
        mean.pose = meanPose({first.pose, second->pose});
        return accept(mean, now);
    }
    // They disagree: the one nearer where the move should have ended.
    if (second && (second->pose.t - expected).norm() < (first.pose.t - expected).norm())
        return accept(*second, now);
    accept(first, now);
}

void MarkerNavigator::finish(MarkerNavRequestKind kind, const std::string& failure) {
    phase_ = Phase::Finished;
    request_ = MarkerNavRequest{kind};
    result_.failure = failure;
}

void MarkerNavigator::decide() {
    // After an averaged fix, arrival means within the aim, not the tolerance: an average is
    // still off by centimetres, and a robot done at 0.09 m by its estimate may stand at 0.15 m.
    // A few tries, then the tolerance.
    MarkerNavParams p = params_;
    if (confirmed_ && aimTries_ < params_.arrival_aim_tries) {
        p.arrival_tolerance_m = std::min(p.arrival_tolerance_m, params_.arrival_aim_m);
        // Within the tolerance nothing stands between the robot and the goal: straight there.
        if (estimate_ && (estimate_->t - destination_).norm() <= params_.arrival_tolerance_m)
            p.direct = true;
    }
    action_ = nextMarkerAction(map_, estimate_, destination_, p,
                               {free_ ? &*free_ : nullptr, drift_, free_ ? &pointEdges_ : nullptr});
    if (confirmed_ && action_.kind == MarkerNavActionKind::Move &&
        (estimate_->t - destination_).norm() <= params_.arrival_tolerance_m)
        ++aimTries_;
    if (action_.plan && action_.plan->over_free_floor)
        result_.free_floor = true;
    switch (action_.kind) {
    case MarkerNavActionKind::Arrived:
        if (params_.confirm_looks > 0 && !confirmed_)
            return startConfirm();
        result_.reached = true;
        result_.arrived_blind = blind_ > 0;
        return finish(MarkerNavRequestKind::Done);
    case MarkerNavActionKind::NoPath:
        return finish(MarkerNavRequestKind::Failed, "no observation-point path to the destination");
    case MarkerNavActionKind::Relocalize:
        ++result_.sweeps;
        phase_ = Phase::Relocalize, sweepIndex_ = 0;
        if (sweep_.empty())
            return finish(MarkerNavRequestKind::Failed,
                          "lost: no mapped code seen in a full head sweep");
        request_ = {MarkerNavRequestKind::Look, sweep_[0]};
        return;
    case MarkerNavActionKind::Move:
        // Near the destination one image's fix is as far off as the move left to make: the
        // last steps are made from averaged fixes, or the robot dithers around the goal.
        if (params_.confirm_looks > 0 && !confirmed_ &&
            (estimate_->t - destination_).norm() <= params_.approach_average_m &&
            bestCodeToLookAt(map_, *estimate_, params_))
            return startConfirm();
        if (result_.moves >= params_.max_moves)
            return finish(MarkerNavRequestKind::Failed,
                          "gave up after " + std::to_string(result_.moves) + " moves");
        phase_ = Phase::Walking;
        request_ = {MarkerNavRequestKind::Walk, 0.0, action_.turn, action_.distance};
        return;
    }
}

void MarkerNavigator::startConfirm() {
    const auto code = bestCodeToLookAt(map_, *estimate_, params_);
    if (!code) {
        if (blind_ > 0)
            return finish(MarkerNavRequestKind::Failed,
                          "arrival not confirmed: on dead reckoning, and no mapped code is "
                          "readable from the destination");
        result_.reached = true; // the fix that said so is all there is
        return finish(MarkerNavRequestKind::Done);
    }
    phase_ = Phase::Confirm;
    confirmCode_ = code->label;
    confirmFixes_.clear();
    confirmSeen_.clear();
    confirmYaws_ = confirmationYaws(map_, *estimate_, params_);
    if (confirmYaws_.empty())
        confirmYaws_.push_back(code->head_yaw);
    confirmLooks_ = 0;
    request_ = {MarkerNavRequestKind::Look, confirmYaws_.front()};
}

void MarkerNavigator::confirmLook(const std::vector<CodeInBody>& seen, double now) {
    ++result_.looks;
    ++confirmLooks_;
    if (const auto f = localizeFromCodes(map_, seen, params_.refine_fixes)) {
        confirmFixes_.push_back(f->pose);
        for (const CodeInBody& c : seen)
            if (map_.codes.count(c.label))
                confirmSeen_.push_back(c);
    }
    const int wanted = params_.confirm_looks;
    if (int(confirmFixes_.size()) < wanted && confirmLooks_ < wanted + 2) {
        // The next view (the robot stands still, so every image's codes are in one body frame).
        request_.head_yaw = confirmYaws_[size_t(confirmLooks_) % confirmYaws_.size()];
        return;
    }
    const bool arriving = (estimate_->t - destination_).norm() <= params_.arrival_tolerance_m;
    if (confirmFixes_.empty() && !arriving) {
        confirmed_ = true; // an approach step: on the estimate it had
        return decide();
    }
    if (confirmFixes_.empty())
        return finish(MarkerNavRequestKind::Failed,
                      "arrival not confirmed: no mapped code read in " +
                          std::to_string(confirmLooks_) + " images at the destination");
    // Every image's codes in one solve: the views' positions hold the heading that one code's
    // face leaves a degree or two off. Without refinement, the images' fixes averaged.
    Pose2 mean = meanPose(confirmFixes_);
    if (params_.refine_fixes)
        if (const auto f = localizeFromCodes(map_, confirmSeen_, true))
            mean = f->pose;
    double var = params_.fix_noise_m * params_.fix_noise_m;
    if (params_.fuse_confirmations && carriedBelief_ && carriedBelief_->moves == result_.moves) {
        const double vc = carriedBelief_->var;
        // Farther apart than three standard deviations: a slip or a push, the images win.
        if ((mean.t - carriedBelief_->pose.t).norm() <= 3.0 * std::sqrt(vc + var)) {
            mean.t = (mean.t * vc + carriedBelief_->pose.t * var) / (vc + var);
            var = vc * var / (vc + var);
            ++result_.fused;
        }
    }
    carriedBelief_.reset();
    confirmedBelief_ = Belief{mean, var, result_.moves};
    estimate_ = mean;
    record(*estimate_, confirmCode_, now);
    blind_ = 0;
    confirmed_ = true; // until the next move: arrived now means done
    decide();
}

void MarkerNavigator::walkDone() {
    if (phase_ != Phase::Walking)
        return;
    confirmed_ = false;
    // Dead reckoning from a confirmation made at this stop: its error grows with the drift.
    carriedBelief_.reset();
    if (confirmedBelief_ && confirmedBelief_->moves == result_.moves) {
        const double e = drift_ * action_.distance;
        carriedBelief_ =
            Belief{action_.expected_pose, confirmedBelief_->var + e * e, result_.moves + 1};
    }
    ++result_.moves;
    result_.commanded_path_m += action_.distance;
    walkedSinceFix_ += action_.distance;
    estimate_ = action_.expected_pose; // dead reckoning until the next fix
    phase_ = Phase::LookAfterMove;
    request_ = {MarkerNavRequestKind::Look, action_.head_yaw};
}

void MarkerNavigator::lookResult(const std::vector<CodeInBody>& seen, double now) {
    if (request_.kind != MarkerNavRequestKind::Look || phase_ == Phase::Finished)
        return;
    if (phase_ == Phase::Confirm)
        return confirmLook(seen, now);
    if (phase_ == Phase::Recheck)
        return recheckLook(seen, now);
    ++result_.looks;
    const bool afterMove = phase_ == Phase::LookAfterMove || phase_ == Phase::SweepAfterMove;
    auto fix = localizeFromCodes(map_, seen, params_.refine_fixes);
    if (afterMove)
        fix = nearerTwin(fix, seen);
    if (const auto f = fix) {
        if (afterMove && params_.fix_gate_m > 0 &&
            (f->pose.t - action_.expected_pose.t).norm() > params_.fix_gate_m) {
            suspect_ = f;
            phase_ = Phase::Recheck; // the same look again
            return;
        }
        return accept(*f, now);
    }
    if (phase_ == Phase::LookAfterMove) {
        ++result_.sweeps;
        phase_ = Phase::SweepAfterMove, sweepIndex_ = 0;
        if (!sweep_.empty()) {
            request_ = {MarkerNavRequestKind::Look, sweep_[0]};
            return;
        }
    } else if (++sweepIndex_ < sweep_.size()) {
        request_ = {MarkerNavRequestKind::Look, sweep_[sweepIndex_]};
        return;
    }
    // A whole sweep without a mapped code.
    if (phase_ == Phase::Relocalize)
        return finish(MarkerNavRequestKind::Failed,
                      "lost: no mapped code seen in a full head sweep");
    if (blind_ < params_.max_blind_moves) {
        // Walk on the commanded pose for a move or two: a code may come into view.
        ++blind_;
        ++result_.blind_moves;
        estimate_ = action_.expected_pose;
        return decide();
    }
    finish(MarkerNavRequestKind::Failed,
           "lost: no mapped code seen after " + std::to_string(blind_) + " moves without one");
}

MarkerNavResult navigateMarkers(const GlobalMap& map, const std::optional<Pose2>& start_estimate,
                                const Eigen::Vector2d& destination, const MarkerNavParams& params,
                                const LookFn& look, const MoveFn& move, const ClockFn& clock,
                                std::optional<FreeSpace> free) {
    const auto now = [&] { return clock ? clock() : 0.0; };
    MarkerNavigator nav(map, start_estimate, destination, params, now(), std::move(free));
    while (true) {
        const MarkerNavRequest r = nav.request();
        if (r.kind == MarkerNavRequestKind::Done || r.kind == MarkerNavRequestKind::Failed)
            return nav.result();
        if (r.kind == MarkerNavRequestKind::Walk) {
            move(r.turn, r.distance);
            nav.walkDone();
        } else {
            const auto seen = look(r.head_yaw);
            nav.lookResult(seen, now());
        }
    }
}

} // namespace waymark
