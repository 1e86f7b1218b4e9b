#include "robot/markers_modality.hpp"

#include "base/input_error.hpp"
#include "base/sha256.hpp"
#include "markers/code_averaging.hpp"
#include "markers/code_pose.hpp"
#include "markers/code_visibility.hpp"
#include "markers/head_geometry.hpp"
#include "markers/local_map.hpp"
#include "markers/marker_map_edit.hpp"
#include "markers/marker_map_io.hpp"
#include "protocol/learn_events.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace waymark {

namespace {

// Link spots tried for one door at most.
constexpr size_t kLinkTries = 4;

} // namespace

bool MarkersModality::goalIs(std::string_view kind) const {
    return goal_ && goal_->code.starts_with(kind);
}

size_t MarkersModality::mapHolding(const std::string& point) const {
    size_t gi = 0;
    while (gi < learning_.global_maps.size() &&
           !learning_.global_maps[gi].observation_points.count(point))
        ++gi;
    return gi;
}

std::set<std::string> MarkersModality::labelsAt(const std::string& point) const {
    std::set<std::string> labels;
    for (const LocalMap& m : learning_.local_maps)
        if (m.observation_point == point)
            for (const MappedCode& c : m.codes)
                labels.insert(c.label);
    return labels;
}

CommandResult MarkersModality::canLearn() const {
    if (!host_.backend.headCamera())
        return CommandError{"unsupported",
                            "markers learning needs a head camera, which this robot lacks"};
    return std::nullopt;
}

void MarkersModality::startLearning(std::string_view mode) {
    learning_ = MarkerMap{};
    sweep_.reset();
    auto_ = mode == "auto";
    explored_ = turnedAtStart_ = exploreWalk_ = standing_ = toFrom_ = false;
    afterMove_ = AfterMove::Nothing;
    at_.clear();
    tried_.clear();
    goal_.reset();
    explorer_.reset();
    exploreStart_.reset();
    scans_.clear();
    scanRanges_.clear();
    resetGoalState();
    if (!auto_) {
        host_.log("info", "learning started (markers): put the robot at an observation point "
                          "and send learn.mark");
        return;
    }
    host_.log("info", "automatic learning started (markers): the robot observes here, then "
                      "walks toward the codes it sees until no new place is left");
    observeHere("");
}

void MarkersModality::observeHere(const std::string& walked_from) {
    startSweep(automaticObservationPointName(learning_.local_maps), walked_from);
}

void MarkersModality::scanStep() {
    const size_t n = size_t(std::max(1, host_.config.markers_explore.scan_directions));
    scanRanges_.push_back(host_.backend.sonarRange().value_or(0.0));
    if (scanRanges_.size() < n) {
        afterMove_ = AfterMove::Scan;
        if (!host_.backend.walk(2.0 * kPi / double(n), 0.0))
            finishExploring("the robot cannot turn in place");
        return;
    }
    scans_[scanPoint_] = SonarScan{std::exchange(scanRanges_, {})};
    // Every turn brings its own heading error: the next walk starts by finding a code again.
    standing_ = false;
    exploreStart_.reset();
    chooseGoal();
}

void MarkersModality::startSweep(const std::string& point, const std::string& walked_from) {
    const HeadCameraInfo* head = host_.backend.headCamera();
    const RuntimeConfig& config = host_.config;
    sweep_ = std::make_unique<ObservationSweep>(point, learningSweepYaws(config.markers_nav),
                                                config.images_per_code, config.code_size,
                                                head->intrinsics, head->height_m);
    sweepFrom_ = walked_from;
    host_.log("info", "head sweep at observation point " + point);
}

std::optional<std::pair<double, double>> MarkersModality::learningDrive() {
    // Learning on its own, the humanoid walks by move commands only: teleop is ignored.
    if (auto_ && !explored_)
        return std::pair{0.0, 0.0};
    return std::nullopt;
}

CommandResult MarkersModality::mark(const protocol::LearnMark& request, std::uint64_t& ticket) {
    ticket = 0;
    if (auto_)
        return CommandError{"bad-state", "learn.mark: the robot learns on its own (mode "
                                         "\"auto\") and chooses its observation points"};
    if (request.crossing && !request.observation_point)
        return CommandError{"bad-request", "learn.mark: markers learning names observation points "
                                           "(\"observation_point\"), not crossings"};
    if (sweep_)
        return CommandError{"bad-state", "a head sweep is already running at observation point " +
                                             sweep_->name()};
    const std::string name = request.observation_point.value_or("");
    startSweep(name.empty() ? automaticObservationPointName(learning_.local_maps) : name, "");
    ticket = sweepTicket_ = nextTicket_++;
    return std::nullopt;
}

std::optional<std::string> MarkersModality::holdsStill() const {
    if (!sweep_)
        return std::nullopt;
    return "the head sweep at observation point " + sweep_->name();
}

CommandResult MarkersModality::checkCarryWhileLearning() const {
    if (auto_ && !explored_)
        return CommandError{"bad-state", "cannot carry the robot while it learns on its own"};
    if (sweep_)
        return CommandError{"bad-state", "cannot carry the robot during its head sweep"};
    return std::nullopt;
}

bool MarkersModality::headBusy() const {
    return host_.backend.time() + 1e-9 < headFreeAt_;
}

std::vector<DetectedCode> MarkersModality::lookWithHead(double yaw) {
    RobotBackend& robot = host_.backend;
    const HeadImage img = robot.captureHead(yaw);
    // The next image waits for this one's processing and for the head to pan.
    headFreeAt_ = robot.time() + host_.config.head_image_s +
                  std::abs(yaw - headYaw_) / std::max(1e-6, host_.config.head_speed);
    headYaw_ = yaw;
    if (img.image.empty())
        return {};
    return detectCodes(img.image, host_.config.code_detector).codes;
}

std::vector<CodeInBody> MarkersModality::codesInBody(const std::vector<DetectedCode>& codes,
                                                     double yaw) const {
    std::vector<CodeInBody> out;
    const HeadCameraInfo* head = host_.backend.headCamera();
    if (!head)
        return out;
    for (const DetectedCode& c : codes)
        if (const auto pose = estimateCodePose(c.corners, host_.config.code_size, head->intrinsics))
            out.push_back({c.label, planarCodeInBody(pose->camera_from_code, yaw, head->height_m)});
    return out;
}

void MarkersModality::tickLearning() {
    if (!sweep_) {
        if (auto_ && !explored_)
            tickExploring();
        return;
    }
    if (headBusy())
        return;
    if (const auto yaw = sweep_->nextYaw()) {
        sweep_->addImage(lookWithHead(*yaw));
        return;
    }
    LocalMapBuild build = sweep_->finish();
    build.map.walked_from = sweepFrom_;
    protocol::LearnMarkReply point;
    point.observation_point = sweep_->name();
    for (const auto& c : build.map.codes)
        point.codes.push_back(c.label);
    for (const auto& r : build.rejected)
        point.rejected.push_back({r.label, r.reason});
    point.added = !build.map.codes.empty();
    const size_t mapsBefore = learning_.global_maps.size();
    if (point.added)
        addLocalMap(learning_, build.map);
    // Learning on its own, a step onto an unchecked line that reaches no mapped code is
    // undone: the point would start a map of its own, and the robot would be lost in it.
    bool unlinked = auto_ && goal_ && goal_->check_line && !toFrom_ &&
                    (!point.added || learning_.global_maps.size() > mapsBefore);
    // The second point at the start, turned about in place, may see none of the first's codes:
    // the turn joins them (dead reckoning of a turn alone).
    if (auto_ && !goal_ && point.added && mapsBefore > 0 &&
        learning_.global_maps.size() > mapsBefore && !build.map.walked_from.empty()) {
        removeLocalMap(learning_, build.map.observation_point);
        build.map.walked_pose = Pose2(0.0, 0.0, kPi);
        addLocalMap(learning_, build.map);
        host_.log("info", "observation point " + sweep_->name() + " shares no code with " +
                              build.map.walked_from + ": joined by the turn about");
    }
    // Where the robot's own estimate puts this point, relative to the point its goal's walk
    // began from (dead reckoning since its last fix).
    std::optional<Pose2> walkedFromStart;
    if (auto_ && goal_ && exploreStart_ && exploreMap_.observation_points.count(goal_->from_point))
        walkedFromStart =
            relativePose(exploreMap_.observation_points.at(goal_->from_point), *exploreStart_);
    // Learning on its own, a point joined through a single code that places it far from where
    // the robot walked is a wrong join (that code's face read as its mirror turns the whole
    // point): discarded like one that links to nothing. Two shared codes fix the point by their
    // positions.
    size_t sharedCodes = 0;
    for (const MappedCode& c : build.map.codes)
        for (const LocalMap& m : learning_.local_maps)
            if (m.observation_point != build.map.observation_point &&
                std::any_of(m.codes.begin(), m.codes.end(),
                            [&](const MappedCode& o) { return o.label == c.label; })) {
                ++sharedCodes;
                break;
            }
    // Not on the walk back from a room: its stops' walks count from a join by dead reckoning,
    // which may itself be the one off (the adjustment weighs the two against each other).
    const bool backStop = goalIs("back/");
    if (auto_ && goal_ && !backStop && !toFrom_ && point.added && !unlinked && walkedFromStart &&
        sharedCodes == 1 && learning_.global_maps.size() == mapsBefore) {
        for (const GlobalMap& g : learning_.global_maps) {
            const auto at = g.observation_points.find(build.map.observation_point);
            const auto from = g.observation_points.find(goal_->from_point);
            if (at == g.observation_points.end() || from == g.observation_points.end())
                continue;
            const Pose2 joined = from->second.inverse() * at->second;
            const Pose2 walked = *walkedFromStart;
            const double off = (joined.t - walked.t).norm();
            const double turned = std::abs(angleDiff(joined.theta, walked.theta));
            const auto& lim = host_.config.markers_explore;
            if (off > lim.join_check_m || turned > lim.join_check_rad) {
                host_.log("warning", "observation point " + sweep_->name() + ": its codes put it " +
                                         std::to_string(off).substr(0, 4) + " m and " +
                                         std::to_string(turned).substr(0, 4) +
                                         " rad from where it walked: a wrong join, discarded");
                removeLocalMap(learning_, build.map.observation_point);
                unlinked = true;
                point.added = false;
            }
        }
    }
    // A kept point records its walk too: the adjustment weighs it with the codes, and it holds
    // the angle of a point joined through one code (whose face may be read degrees off).
    if (!unlinked && point.added && walkedFromStart && !build.map.walked_pose &&
        build.map.walked_from == goal_->from_point) {
        removeLocalMap(learning_, build.map.observation_point);
        build.map.walked_pose = walkedFromStart;
        addLocalMap(learning_, build.map);
    }
    // Past an opening or round a corner, a point that shares one code with the map and brings
    // new ones starts a region whose angle rests on that code's face: walked back from like a
    // room joined by a walk.
    const bool entering = goalIs("open/") || goalIs("step/");
    if (auto_ && entering && !unlinked && point.added && walkedFromStart && sharedCodes == 1 &&
        build.map.codes.size() >= 3 && build.map.walked_from == goal_->from_point &&
        walkedFromStart->t.norm() >= 1.5 * host_.config.markers_explore.link_step_m) {
        host_.log("info", "observation point " + sweep_->name() +
                              " joins the map through one code: walking back to " +
                              goal_->from_point + " to link it better");
        returnTo_ = goal_->from_point;
    }
    if (unlinked && point.added) {
        removeLocalMap(learning_, build.map.observation_point);
        // A point past a door sees only the room beyond: it joins the map by dead reckoning
        // from the point it walked from (the way there is known, its codes are not).
        if (walkedFromStart && build.map.walked_from == goal_->from_point) {
            build.map.walked_pose = walkedFromStart;
            addLocalMap(learning_, build.map);
            unlinked = learning_.global_maps.size() > mapsBefore;
            if (unlinked)
                removeLocalMap(learning_, build.map.observation_point);
            else {
                host_.log("info", "observation point " + sweep_->name() +
                                      " shares no code with the map: joined by dead reckoning "
                                      "from " +
                                      goal_->from_point);
                returnTo_ = goal_->from_point;
            }
        }
    }
    point.images = std::int64_t(sweep_->images());
    point.global_maps = std::int64_t(learning_.global_maps.size());
    host_.events.push_back(protocol::learnEvent(point));
    // The first rejections' reasons: a point that maps nothing says why.
    std::string why;
    for (size_t i = 0; i < point.rejected.size() && i < 3; ++i)
        why += (i ? "; " : ": ") + point.rejected[i].label + " " + point.rejected[i].reason;
    host_.log(point.added ? "info" : "warning",
              "observation point " + sweep_->name() + ": " + std::to_string(point.codes.size()) +
                  " codes mapped, " + std::to_string(point.rejected.size()) + " rejected" +
                  (point.added ? "" : " (not added: no code mapped)") + why);
    if (point.added && !unlinked && mapsBefore > 0 && learning_.global_maps.size() > mapsBefore)
        // The operator's cue: without a shared code the maps cannot be joined.
        host_.log("warning", "observation point " + sweep_->name() +
                                 " shares no code with the points before it: it starts global "
                                 "map " +
                                 std::to_string(learning_.global_maps.size()) +
                                 "; add a point between them that sees codes of both");
    if (point.added && mapsBefore > 0 && learning_.global_maps.size() <= mapsBefore) {
        // Joined through a single code, the point's angle rests on that code's face direction,
        // the least certain part of a code's pose; two shared codes fix it by their positions.
        size_t most = 0;
        std::string via;
        for (const LocalMap& m : learning_.local_maps) {
            if (m.observation_point == build.map.observation_point)
                continue;
            std::vector<std::string> shared;
            for (const MappedCode& a : m.codes)
                for (const MappedCode& b : build.map.codes)
                    if (a.label == b.label)
                        shared.push_back(a.label);
            if (shared.size() > most)
                most = shared.size(), via = shared.front();
        }
        if (most == 1)
            host_.log("warning", "observation point " + sweep_->name() + " shares only one code (" +
                                     via +
                                     ") with any point before it: a point that reads two of "
                                     "their codes holds the map's angle better");
    }
    if (!auto_)
        outcomes_.push_back({sweepTicket_, std::nullopt, std::move(point)});
    if (auto_ && !unlinked && nextBackStep(sweep_->name(), point.added)) {
        sweep_.reset();
        return;
    }
    const auto roomCode = [&](const std::string& l) { return linkRoomCodes_.count(l) > 0; };
    if (auto_ && goalIs("link/") && !linkSpots_.empty() &&
        (std::none_of(point.codes.begin(), point.codes.end(), roomCode) ||
         std::all_of(point.codes.begin(), point.codes.end(), roomCode))) {
        // The spot missed a side: the door is narrower or elsewhere than the walk showed, or
        // the room's codes are, placed by the join still to be made.
        host_.log("info", "observation point " + sweep_->name() +
                              " did not read codes of both sides of the door");
        if (point.added && !unlinked)
            at_ = sweep_->name();
        standing_ = point.added && !unlinked;
        sweep_.reset();
        if (nextLinkSpot())
            return;
        return chooseGoal();
    }
    if (unlinked && !point.added && stepDeeper(point))
        return;
    if (unlinked) {
        host_.log("warning", "observation point " + sweep_->name() +
                                 " reads no mapped code: discarded, walking back to " +
                                 goal_->from_point);
        sweep_.reset();
        const Pose2 from = exploreMap_.observation_points.at(goal_->from_point);
        const Eigen::Vector2d here = exploreStart_.value_or(Pose2(goal_->spot, 0.0)).t;
        const double back = (here - from.t).norm();
        // After the turn about and the walk back the robot faces away from the spot.
        const Eigen::Vector2d away = from.t - goal_->spot;
        const double awayYaw = std::atan2(away.y(), away.x());
        // Past a door the robot sees only the room beyond; in the doorway it sees both: back
        // halfway and look again before giving the line up.
        const bool lookHalfway = !halfway_ && back >= 2.0 * 0.35;
        // From halfway the robot already faces the point: no second turn about.
        const double turn = halfway_ ? 0.0 : kPi;
        halfway_ = lookHalfway;
        at_ = goal_->from_point;
        standing_ = false;
        afterMove_ = lookHalfway ? AfterMove::Sweep : AfterMove::ChooseGoal;
        exploreStart_ =
            Pose2(lookHalfway ? Eigen::Vector2d(0.5 * (here + from.t)) : from.t, awayYaw);
        if (lookHalfway)
            host_.log("info", "looking again halfway back to " + goal_->from_point);
        if (!host_.backend.walk(turn, lookHalfway ? 0.5 * back : back))
            finishExploring("the robot cannot walk back");
        return;
    }
    if (point.added || at_.empty())
        at_ = sweep_->name();
    standing_ = point.added;
    sweep_.reset();
    if (auto_ && !turnedAtStart_) {
        // The head sees about 150 degrees either side: turn about once at the start, so that
        // the first two points see all around.
        turnedAtStart_ = true;
        afterMove_ = AfterMove::Sweep;
        if (!host_.backend.walk(kPi, 0.0))
            finishExploring("the robot cannot turn in place");
    } else if (auto_ && point.added && !returnTo_.empty()) {
        walkBack(at_, std::exchange(returnTo_, {}));
    } else if (auto_ && point.added && host_.backend.sonarRange()) {
        // The sonars round the point find its openings (a door no code is seen through).
        scanPoint_ = at_;
        scanRanges_.clear();
        scanStep();
    }
}

void MarkersModality::resetGoalState() {
    halfway_ = deeper_ = false;
    aimStep_ = 0;
    returnTo_.clear();
    aimOffset_ = 0.0;
    lineFree_ = 0.0;
    backLeft_ = backStep_ = 0.0;
    backStops_.clear();
    backRoom_.clear();
    linkSpots_.clear();
}

void MarkersModality::walkBack(const std::string& room, const std::string& from) {
    // A room joined by one walk takes that walk's heading error, and one joined through one code
    // takes that code's face error. Straight back over the same line by dead reckoning alone (no
    // fix on the way: the room's codes are placed by the join), the robot stops every
    // link_step_m to sweep: by the door a stop may read codes of both sides, which fix the
    // room by their positions, and the last, beside `from`, closes a second walk.
    const size_t gi = mapHolding(room);
    if (gi == learning_.global_maps.size() ||
        !learning_.global_maps[gi].observation_points.count(from))
        return chooseGoal();
    exploreMap_ = learning_.global_maps[gi];
    const Pose2 r = exploreMap_.observation_points.at(room);
    const Eigen::Vector2d to = exploreMap_.observation_points.at(from).t - r.t;
    const double dist = to.norm();
    const double turn = angleDiff(std::atan2(to.y(), to.x()), r.theta);
    const double link = std::max(0.1, host_.config.markers_explore.link_step_m);
    const int steps = std::max(1, int(std::ceil(dist / link - 1e-6)));
    backStep_ = dist / steps;
    backLeft_ = dist - backStep_;
    backStops_ = {room};
    backRoom_ = labelsAt(room);
    for (const LocalMap& m : learning_.local_maps)
        if (m.observation_point != room)
            for (const MappedCode& c : m.codes)
                backRoom_.erase(c.label);
    goal_ = MarkerExploreGoal{gi, room, "back/" + from, r.t + to, dist, false};
    tried_.insert({room, goal_->code});
    exploreStart_ = Pose2(r.t + to * (backStep_ / std::max(dist, 1e-9)), r.theta + turn);
    legs_.clear();
    toFrom_ = false;
    at_ = room;
    standing_ = false;
    afterMove_ = AfterMove::Sweep;
    host_.log("info", "walking back from " + room + " to " + from + " by dead reckoning, " +
                          std::to_string(steps) + " stops " +
                          std::to_string(backStep_).substr(0, 4) +
                          " m apart, to link the two by their codes and a second walk");
    if (!host_.backend.walk(turn, backStep_))
        finishExploring("the robot cannot walk back");
}

bool MarkersModality::nextBackStep(const std::string& stop, bool added) {
    if (!goalIs("back/") || !exploreStart_)
        return false;
    if (added)
        backStops_.push_back(stop);
    if (backLeft_ <= 1e-3) {
        backLeft_ = 0.0;
        if (added)
            at_ = stop;
        standing_ = added;
        return goLink();
    }
    if (added) {
        // The next stop's walk counts from this one, from where dead reckoning put it.
        exploreMap_.observation_points[stop] = *exploreStart_;
        goal_->from_point = stop;
        at_ = stop;
    }
    const double d = std::min(backStep_, backLeft_);
    backLeft_ -= d;
    const double a = exploreStart_->theta;
    exploreStart_ = Pose2(exploreStart_->t + d * Eigen::Vector2d(std::cos(a), std::sin(a)), a);
    standing_ = false;
    afterMove_ = AfterMove::Sweep;
    if (!host_.backend.walk(0.0, d))
        finishExploring("the robot cannot walk back");
    return true;
}

bool MarkersModality::goLink() {
    const std::vector<std::string> stops = std::exchange(backStops_, {});
    const std::set<std::string> room = std::exchange(backRoom_, {});
    if (stops.size() < 2 || room.empty())
        return false;
    const size_t gi = mapHolding(stops.front());
    if (gi == learning_.global_maps.size())
        return false;
    const GlobalMap& g = learning_.global_maps[gi];
    std::vector<LinkStop> walked;
    for (const std::string& name : stops) {
        const auto at = g.observation_points.find(name);
        if (at == g.observation_points.end())
            continue;
        walked.push_back({name, at->second.t, labelsAt(name)});
    }
    // Predicted near the sweep's own limits (the proven view, times the averaging's margin):
    // a door shows few codes of both sides, and a spot that misses costs one sweep.
    LinkSpotParams params;
    const CodeVisibility vis = visibilityForCodeSize(host_.config.code_size);
    const double margin = 0.95 * CodeAveragingParams{}.proven_view_margin;
    params.view_distance_m = margin * vis.range_m;
    params.view_angle = margin * vis.max_angle;
    // The gap only as wide as the walk through it shows for sure (the robot's width), not a
    // door's usual 0.8 m: a walk may cross a door off its middle, and a line of sight through
    // the gap's unseen side then meets the jamb (office-wing-auto seed 16, at 0.25 m either
    // side: three spots read the hall's code only).
    params.door_half_m = 0.15;
    params.along_m = {0.0, 0.15, -0.15, 0.3, -0.3, 0.45, -0.45, 0.6, -0.6, 0.75, -0.75, 0.9, -0.9};
    const std::string key = "link/" + stops.front();
    if (std::any_of(tried_.begin(), tried_.end(), [&](const auto& t) { return t.second == key; }))
        return false;
    linkSpots_ = findLinkSpots(walked, room, g.codes, params);
    // A few tries: a spot the sonars find blocked, or whose sweep misses a side, gives way to
    // the next.
    if (linkSpots_.size() > kLinkTries)
        linkSpots_.resize(kLinkTries);
    linkMap_ = gi;
    linkRoom_ = stops.front();
    linkRoomCodes_ = room;
    if (!linkSpots_.empty())
        host_.log("info", "no stop of the walk back read codes of both sides of the door: " +
                              std::to_string(linkSpots_.size()) + " spots beside it should");
    else if (!walked.empty())
        host_.log("info", "no link spot for room " + stops.front() +
                              ": a stop read three codes of both sides, no door shows between the "
                              "stops, or no spot beside it should read more");
    return nextLinkSpot();
}

bool MarkersModality::nextLinkSpot() {
    if (linkSpots_.empty())
        return false;
    const LinkSpot link = linkSpots_.front();
    linkSpots_.erase(linkSpots_.begin());
    const auto list = [](const std::vector<std::string>& labels) {
        std::string out;
        for (const auto& l : labels)
            out += (out.empty() ? "" : ", ") + l;
        return out;
    };
    host_.log("info", "beside " + link.near_stop + " the robot should read " + list(link.room) +
                          " of room " + linkRoom_ + " with " + list(link.others));
    goal_ = MarkerExploreGoal{linkMap_, link.near_stop, "link/" + linkRoom_, link.spot, 0.0, true};
    goal_->approach = link.approach;
    // The codes it should read lie on both sides of it, and the head sees about 150 degrees
    // either way: it sweeps facing their middle (office-wing-auto seed 12 arrived facing away
    // from the room's code and read the hall's only).
    Eigen::Vector2d toward = Eigen::Vector2d::Zero();
    const auto& codes = learning_.global_maps[linkMap_].codes;
    for (const auto* side : {&link.room, &link.others})
        for (const std::string& label : *side)
            if (const auto c = codes.find(label); c != codes.end())
                toward += (c->second.pose.t - link.spot).normalized();
    linkFacing_.reset();
    if (toward.norm() > 1e-6)
        linkFacing_ = std::atan2(toward.y(), toward.x());
    startGoal();
    return true;
}

bool MarkersModality::stepDeeper(const protocol::LearnMarkReply& point) {
    // Just past a door the room's codes may all be beyond the proven range (the step into an
    // opening stops open_step_m on): farther in along the same line the robot looks again.
    // From the doorway the jambs cut the sonars' cone; past them it sees the room, so the line
    // on is checked from here (faceSpot).
    if (deeper_ || halfway_ || !goalIs("open/") || lineFree_ <= 0)
        return false;
    const bool tooFar =
        std::any_of(point.rejected.begin(), point.rejected.end(), [](const auto& r) {
            return r.reason.find("beyond the proven range") != std::string::npos;
        });
    const Eigen::Vector2d line = goal_->spot - lineFrom_;
    const double walked = line.norm();
    if (!tooFar || walked <= 0)
        return false;
    const double step = host_.config.markers_explore.open_step_m;
    deeper_ = true;
    host_.log("info", "observation point " + sweep_->name() + ": its codes are too far; " +
                          std::to_string(step).substr(0, 4) + " m farther in to look again");
    sweep_.reset();
    goal_->spot = lineFrom_ + line * ((walked + step) / walked);
    at_ = goal_->from_point;
    standing_ = false;
    faceSpot();
    return true;
}

std::optional<MarkerNavRequestKind> MarkersModality::driveNavigator(MarkerNavigator& nav,
                                                                    bool& walkIssued) {
    RobotBackend& robot = host_.backend;
    if (robot.walking())
        return std::nullopt;
    if (walkIssued) {
        walkIssued = false;
        nav.walkDone();
        pose_ = nav.estimate();
    }
    const MarkerNavRequest req = nav.request();
    if (req.kind == MarkerNavRequestKind::Done || req.kind == MarkerNavRequestKind::Failed)
        return req.kind;
    if (headBusy())
        return std::nullopt; // the last image is still being processed
    if (req.kind == MarkerNavRequestKind::Walk) {
        if (!robot.walk(req.turn, req.distance))
            return MarkerNavRequestKind::Failed;
        walkIssued = true;
        return std::nullopt;
    }
    const size_t fixes = nav.result().estimates.size();
    const auto seen = codesInBody(lookWithHead(req.head_yaw), req.head_yaw);
    nav.lookResult(seen, robot.time());
    if (nav.result().estimates.size() > fixes)
        ++host_.corrections;
    pose_ = nav.estimate();
    return std::nullopt;
}

void MarkersModality::tickExploring() {
    RobotBackend& robot = host_.backend;
    if (afterMove_ != AfterMove::Nothing) {
        if (robot.walking())
            return;
        const AfterMove next = std::exchange(afterMove_, AfterMove::Nothing);
        if (next == AfterMove::Sweep)
            observeHere(at_);
        else if (next == AfterMove::ChooseGoal)
            chooseGoal();
        else if (next == AfterMove::Scan)
            scanStep();
        else
            checkLineAndGo();
        return;
    }
    if (explorer_) {
        const auto end = driveNavigator(*explorer_, exploreWalk_);
        if (!end)
            return;
        exploreStart_ = explorer_->estimate();
        const bool reached = *end == MarkerNavRequestKind::Done;
        const std::string failure = explorer_->result().failure;
        explorer_.reset();
        standing_ = false;
        if (reached && !legs_.empty())
            return nextLeg();
        if (reached && toFrom_) {
            // At the goal's point: face the unchecked line, then let the sonars judge it.
            toFrom_ = false;
            at_ = goal_->from_point;
            faceSpot();
            return;
        }
        tried_.insert({goal_->from_point, goal_->code});
        if (reached && goalIs("link/") && linkFacing_ && exploreStart_) {
            const double turn = angleDiff(*linkFacing_, exploreStart_->theta);
            exploreStart_ = Pose2(exploreStart_->t, *linkFacing_);
            at_ = goal_->from_point;
            afterMove_ = AfterMove::Sweep;
            if (!robot.walk(turn, 0.0))
                finishExploring("the robot cannot turn in place");
            return;
        }
        if (reached) {
            observeHere(goal_->from_point);
            return;
        }
        host_.log("warning", "could not reach the place near code " + goal_->code + " from " +
                                 goal_->from_point + ": " + failure);
        if (exploreStart_)
            if (const auto near = closestObservationPoint(exploreMap_, exploreStart_->t))
                at_ = *near;
    }
    chooseGoal();
}

std::optional<Pose2> MarkersModality::explorePose() const {
    // Standing at point at_ (just observed there), the robot's pose is that point's; else the
    // last walk's estimate (none: the next navigator relocalizes with a sweep first).
    if (standing_ && exploreMap_.observation_points.count(at_))
        return exploreMap_.observation_points.at(at_);
    return exploreStart_;
}

void MarkersModality::chooseGoal() {
    if (at_.empty())
        return finishExploring("no code seen from the start, either way");
    const int limit = host_.config.markers_explore.max_points;
    if (int(learning_.local_maps.size()) >= limit)
        return finishExploring("the limit of " + std::to_string(limit) + " observation points");
    resetGoalState();
    goal_ = nextExploreGoal(learning_, at_, tried_, host_.config.markers_explore, scans_);
    if (!goal_)
        return finishExploring("");
    startGoal();
}

void MarkersModality::startGoal() {
    exploreMap_ = learning_.global_maps[goal_->global_map];
    toFrom_ = false;
    // The way: the passages from the robot's point to the goal's, one straight leg each (a
    // plan made afresh after every move could head for a point behind a wall), then the line.
    legs_.clear();
    for (const auto& p : shortestObservationPath(exploreMap_, at_, goal_->from_point))
        if (p != at_ || !standing_)
            legs_.push_back(exploreMap_.observation_points.at(p).t);
    if (goal_->check_line) {
        if (goal_->approach)
            legs_.push_back(*goal_->approach);
        if (legs_.empty())
            return faceSpot();
        toFrom_ = true; // first to the point the line starts from
    } else {
        legs_.push_back(goal_->spot);
    }
    nextLeg();
}

void MarkersModality::nextLeg() {
    const Eigen::Vector2d to = legs_.front();
    legs_.erase(legs_.begin());
    startWalk(to);
}

void MarkersModality::startWalk(const Eigen::Vector2d& to) {
    MarkerNavParams params = host_.config.markers_nav;
    // A place to observe from needs no exactness (the sweep places it), but the spot that reads
    // both sides of a door through it does, and so does the point an opening is stepped into
    // from: the scan's direction holds from where the scan was made (0.3 m to the side, the
    // door's jamb stood in the way: office-wing-auto seed 17 lost room b so).
    const bool link = goalIs("link/") && (!toFrom_ || legs_.empty());
    const bool scanned = toFrom_ && legs_.empty() && goalIs("open/");
    if (!link && !scanned)
        params.arrival_tolerance_m = std::max(params.arrival_tolerance_m, 0.3);
    params.confirm_looks = 0; // a place to observe from needs no exactness: the sweep places it
    params.direct = true;
    // Exploration keeps the paper's one-code fix: measured, the refined fix sends it elsewhere
    // and two-rooms-auto then maps 11 of its 16 codes, not 16 (not understood yet).
    params.refine_fixes = false;
    explorer_ = std::make_unique<MarkerNavigator>(exploreMap_, explorePose(), to, params,
                                                  host_.backend.time());
    exploreWalk_ = false;
    host_.log("info", "walking from " + goal_->from_point + " toward " + goal_->code);
}

void MarkersModality::faceSpot() {
    const std::optional<Pose2> pose = explorePose();
    if (!pose) {
        tried_.insert({goal_->from_point, goal_->code});
        return chooseGoal();
    }
    const Eigen::Vector2d to = goal_->spot - pose->t;
    const double turn = angleDiff(std::atan2(to.y(), to.x()), pose->theta);
    exploreStart_ = Pose2(pose->t, pose->theta + turn);
    standing_ = false;
    afterMove_ = AfterMove::CheckLine;
    if (!host_.backend.walk(turn, 0.0))
        finishExploring("the robot cannot turn in place");
}

void MarkersModality::checkLineAndGo() {
    const double line = (goal_->spot - exploreStart_->t).norm();
    const std::optional<double> range = host_.backend.sonarRange();
    // Beyond the line the sonars must find room to stop; a link spot is chosen 0.35 m or more
    // off the door's wall, on the mapped side of it, and needs less.
    const double beyond = goalIs("link/") ? 0.15 : 0.3;
    if (range && *range >= line + beyond) {
        const bool turned = aimOffset_ != 0.0;
        const double a = exploreStart_->theta;
        if (turned) {
            // Found turned off the scan's direction: the spot lies that way now.
            goal_->spot = exploreStart_->t + line * Eigen::Vector2d(std::cos(a), std::sin(a));
            host_.log("info", "the way toward " + goal_->code + " is free " +
                                  std::to_string(aimOffset_).substr(0, 4) +
                                  " rad off the scan's direction");
        }
        aimStep_ = 0;
        aimOffset_ = 0.0;
        lineFrom_ = exploreStart_->t;
        lineFree_ = *range;
        if (!turned)
            return startWalk(goal_->spot);
        // Walked as the sonars checked it, by dead reckoning: the navigator's re-aim after a
        // fix would leave that line, and the door is a few degrees wide (corridor-mini's
        // learner, found free 0.42 rad off, walked through the wall so).
        tried_.insert({goal_->from_point, goal_->code});
        exploreStart_ = Pose2(goal_->spot, a);
        at_ = goal_->from_point;
        standing_ = false;
        afterMove_ = AfterMove::Sweep;
        if (!host_.backend.walk(0.0, line))
            finishExploring("the robot cannot walk");
        return;
    }
    // A door the scan found fills the sonars' cone by a few degrees only, and the turns since
    // (the scan's own, the walk back, facing the spot) each bring heading error: look about
    // before giving the opening up.
    // The cone passes a door a metre off only when aimed within a few degrees of its middle:
    // 0.07 rad steps, nearest first (0.2 rad steps missed office-wing-auto seed 13's room c).
    static constexpr std::array<double, 12> kAim = {0.07, -0.07, 0.14, -0.14, 0.21, -0.21,
                                                    0.28, -0.28, 0.35, -0.35, 0.42, -0.42};
    if (range && goalIs("open/") && aimStep_ < kAim.size()) {
        const double turn = kAim[aimStep_++] - aimOffset_;
        aimOffset_ += turn;
        exploreStart_ = Pose2(exploreStart_->t, exploreStart_->theta + turn);
        afterMove_ = AfterMove::CheckLine;
        if (!host_.backend.walk(turn, 0.0))
            finishExploring("the robot cannot turn in place");
        return;
    }
    aimStep_ = 0;
    aimOffset_ = 0.0;
    tried_.insert({goal_->from_point, goal_->code});
    host_.log("info", range ? "the sonars hear an obstacle " + std::to_string(*range) +
                                  " m ahead, toward " + goal_->code + ": not walking there"
                            : "no sonar to check the way toward " + goal_->code);
    if (goalIs("link/") && nextLinkSpot())
        return;
    chooseGoal();
}

void MarkersModality::finishExploring(const std::string& why) {
    explored_ = true;
    explorer_.reset();
    size_t codes = 0;
    for (const auto& g : learning_.global_maps)
        codes += g.codes.size();
    protocol::MarkersExplored explored{std::int64_t(learning_.local_maps.size()),
                                       std::int64_t(learning_.global_maps.size()),
                                       std::int64_t(codes), std::nullopt};
    if (!why.empty())
        explored.stopped = why;
    host_.events.push_back(protocol::learnEvent(explored));
    host_.log(why.empty() ? "info" : "warning",
              "automatic learning done: " + std::to_string(learning_.local_maps.size()) +
                  " observation points, " + std::to_string(codes) + " codes" +
                  (why.empty() ? " (no place left to observe from)" : " (stopped: " + why + ")"));
}

CommandResult MarkersModality::canStopLearning() const {
    if (sweep_)
        return CommandError{"bad-state", "a head sweep is running at observation point " +
                                             sweep_->name() + ": wait for its learn.mark reply"};
    return std::nullopt;
}

CommandResult MarkersModality::stopLearning(std::string& mapId) {
    if (learning_.local_maps.empty())
        return CommandError{"learning-failed", "no observation point with a mapped code"};
    setMap(std::exchange(learning_, MarkerMap{}));
    mapId = mapId_;
    size_t codes = 0;
    for (const auto& g : map_->global_maps)
        codes += g.codes.size();
    host_.log("info", "marker map " + mapId.substr(0, 12) +
                          " learned: " + std::to_string(map_->local_maps.size()) +
                          " observation points, " + std::to_string(map_->global_maps.size()) +
                          " global maps, " + std::to_string(codes) + " codes");
    return std::nullopt;
}

void MarkersModality::setMap(MarkerMap map) {
    map_ = std::move(map);
    mapId_ = sha256Hex(markerMapToJson(*map_).dump());
    missions_.clear();
    pose_.reset();
}

std::optional<MarkerNavResult> MarkersModality::navResult() const {
    if (navigator_)
        return navigator_->result();
    return lastResult_;
}

void MarkersModality::abandonLearning() {
    explorer_.reset();
    auto_ = explored_ = toFrom_ = false;
    afterMove_ = AfterMove::Nothing;
    if (sweep_) {
        outcomes_.push_back({sweepTicket_,
                             CommandError{"bad-state", "emergency stop: the head sweep at " +
                                                           sweep_->name() + " was abandoned"},
                             {}});
        sweep_.reset();
    }
    learning_ = MarkerMap{};
}

std::vector<MarkOutcome> MarkersModality::takeMarkOutcomes() {
    std::vector<MarkOutcome> out;
    out.swap(outcomes_);
    return out;
}

std::optional<protocol::MapGetReply> MarkersModality::mapReply() const {
    if (!map_)
        return std::nullopt;
    return protocol::MapGetReply{nullptr, markerMapToJson(*map_), nullptr};
}

void MarkersModality::restoreMap(const protocol::MapGetReply& saved) {
    if (saved.marker_map.is_null())
        throw InputError("saved map", "", "not a marker map (markers)");
    setMap(parseMarkerMap(saved.marker_map, "the saved marker map"));
}

void MarkersModality::clearMap() {
    map_.reset();
    missions_.clear();
}

std::optional<nlohmann::ordered_json>
MarkersModality::missionDocument(const std::string& id) const {
    const auto it = missions_.find(id);
    if (it == missions_.end())
        return std::nullopt;
    return markerMissionToJson(it->second);
}

bool MarkersModality::readsMission(const nlohmann::ordered_json& doc) const {
    return doc.is_object() && doc.value("format", "") == kMarkerMissionFormat;
}

CommandResult MarkersModality::uploadMission(const nlohmann::ordered_json& doc,
                                             const std::string& id) {
    MarkerMission m;
    try {
        m = parseMarkerMission(doc, "mission_json");
    } catch (const InputError& e) {
        return CommandError{"bad-mission", e.what()};
    }
    if (!map_)
        return CommandError{"no-map", "the robot has no marker map: learn one first"};
    const auto& globals = map_->global_maps;
    const auto g = std::find_if(globals.begin(), globals.end(),
                                [&](const GlobalMap& x) { return x.id == m.global_map; });
    if (g == globals.end()) {
        std::string ids;
        for (const auto& x : globals)
            ids += (ids.empty() ? "" : ", ") + std::to_string(x.id);
        return CommandError{"map-mismatch", "mission_json: /global_map: the marker map has no "
                                            "global map " +
                                                std::to_string(m.global_map) + " (it has " + ids +
                                                ")"};
    }
    missions_[id] = m;
    return std::nullopt;
}

CommandResult MarkersModality::startMission(const std::string& id) {
    const MarkerMission& mission = missions_.at(id);
    for (const auto& g : map_->global_maps)
        if (g.id == mission.global_map)
            navMap_ = g;
    // The humanoid localizes itself with a head sweep first: no start pose is needed.
    const MarkerNavParams& params = host_.config.markers_nav;
    navigator_ = std::make_unique<MarkerNavigator>(
        navMap_, std::nullopt, mission.destination, params, host_.backend.time(),
        params.free_floor ? std::optional(freeSpaceOf(*map_, navMap_)) : std::nullopt);
    walkIssued_ = false;
    pose_.reset();
    startDistance_ = 0.0;
    return std::nullopt;
}

std::optional<MissionEnd> MarkersModality::tickNavigating() {
    const auto end = driveNavigator(*navigator_, walkIssued_);
    if (pose_ && startDistance_ == 0.0)
        startDistance_ = (pose_->t - navigator_->destination()).norm();
    if (!end)
        return std::nullopt;
    if (*end == MarkerNavRequestKind::Done)
        return MissionEnd{protocol::MissionState::Done, ""};
    const std::string& failure = navigator_->result().failure;
    return MissionEnd{protocol::MissionState::Failed,
                      failure.empty() ? "the robot cannot execute a move command" : failure};
}

void MarkersModality::endMission() {
    if (navigator_)
        lastResult_ = navigator_->result();
    navigator_.reset();
    walkIssued_ = false;
}

void MarkersModality::fillTelemetry(Telemetry& t, bool learning) const {
    (void)learning;
    // Marker maps have no odometry frame: the pose is the last fix carried by the moves since
    // (in the mission's global map), the origin before any fix.
    t.pose = pose_.value_or(Pose2());
    if (navigator_) {
        t.step = static_cast<size_t>(navigator_->result().moves);
        if (pose_) {
            const double d = (pose_->t - navigator_->destination()).norm();
            const double d0 = std::max(startDistance_, d);
            t.progress = d0 > 0 ? std::clamp(1.0 - d / d0, 0.0, 1.0) : 1.0;
        }
    }
}

} // namespace waymark
