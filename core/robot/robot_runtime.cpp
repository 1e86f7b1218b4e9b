#include "robot/robot_runtime.hpp"

#include "robot/lights_modality.hpp"
#include "robot/markers_modality.hpp"
#include "robot/topo_modality.hpp"

#include "base/input_error.hpp"
#include "base/json_file.hpp"
#include "protocol/learn_events.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace waymark {

RobotRuntime::RobotRuntime(std::unique_ptr<RobotBackend> backend, RuntimeConfig config)
    : backend_(std::move(backend)),
      config_(std::move(config)), host_{*backend_,  config_,      estimator_,
                                        travelled_, corrections_, events_} {
    estimator_.addOdometry(backend_->time(), backend_->odometry());
    lastOdometry_ = backend_->odometry();
    modalities_.push_back(std::make_unique<LightsModality>(host_));
    modalities_.push_back(std::make_unique<MarkersModality>(host_));
    // The topological modality plugs in through the same seam a new modality would use.
    addModality([](const ModalityHost& host) { return std::make_unique<TopoModality>(host); });
}

void RobotRuntime::addModality(const ModalityFactory& make) {
    std::unique_ptr<Modality> m = make(host_);
    if (!m)
        throw std::invalid_argument("addModality: the factory made no modality");
    // learn.start and modality<M>() find a modality by its name: two of one name would make
    // the second unreachable (or the cast of modality<M>() wrong).
    if (findModality(std::string(m->name())))
        throw std::invalid_argument("addModality: a modality named \"" + std::string(m->name()) +
                                    "\" is already there");
    modalities_.push_back(std::move(m));
}

std::optional<protocol::MapGetReply> RobotRuntime::mapReply() const {
    return current_ ? current_->mapReply() : std::nullopt;
}

Modality* RobotRuntime::findModality(const std::string& name) const {
    for (const auto& m : modalities_)
        if (m->name() == name)
            return m.get();
    return nullptr;
}

void RobotRuntime::robotCarried() {
    for (const auto& m : modalities_)
        m->carried();
}

std::vector<RuntimeEvent> RobotRuntime::takeEvents() {
    std::vector<RuntimeEvent> out;
    out.swap(events_);
    return out;
}

void RobotRuntime::tick() {
    double v = 0, w = 0;
    const bool teleopFresh = backend_->time() - teleopAt_ <= config_.teleop_timeout;
    if (state_ == RobotState::Learning && learning_->holdsStill()) {
        // The robot stands still (a head sweep).
    } else if (state_ == RobotState::Learning) {
        if (auto own = learning_->learningDrive()) {
            std::tie(v, w) = *own; // the modality explores by itself
        } else if (tourRunning_) {
            SimulationFacet* sim = backend_->simulation(); // tours run only when simulated
            if (auto cmd = sim->tourCommand()) {
                std::tie(v, w) = *cmd;
            } else {
                tourRunning_ = false;
                events_.push_back(protocol::learnEvent(protocol::kLearnTourDone));
                host_.log("info", "learning tour done");
            }
            if (auto mark = sim->takeTourMark())
                learning_->tourMark(*mark);
        } else if (teleopFresh) {
            v = teleopV_, w = teleopW_;
        }
    } else if (state_ == RobotState::Navigating) {
        std::tie(v, w) = active_->control();
    } else if (state_ == RobotState::Idle && teleopFresh) {
        v = teleopV_, w = teleopW_;
    }
    backend_->drive(v, w, config_.dt);
    lastV_ = v, lastW_ = w;
    estimator_.addOdometry(backend_->time(), backend_->odometry());
    travelled_ += (backend_->odometry().t - lastOdometry_.t).norm();
    lastOdometry_ = backend_->odometry();
    if (state_ == RobotState::Learning)
        learning_->tickLearning();
    if (state_ == RobotState::Navigating)
        if (const auto end = active_->tickNavigating())
            finishMission(*end);
}

void RobotRuntime::finishMission(const MissionEnd& end) {
    events_.push_back(protocol::MissionEvent{activeMission_, end.state, end.reason, std::nullopt});
    host_.log(end.state == protocol::MissionState::Done ? "info" : "warning",
              "mission " + activeMission_ + " " + std::string(protocol::toString(end.state)) +
                  (end.reason.empty() ? "" : ": " + end.reason));
    // Telemetry's `mission` is null once no mission runs (a finished one read 0 % progress).
    activeMission_.clear();
    active_->endMission();
    active_ = nullptr;
    backend_->stopWalk();
    state_ = end.state == protocol::MissionState::Failed ? RobotState::Stopped : RobotState::Idle;
}

void RobotRuntime::makeCurrent(Modality* m) {
    for (const auto& other : modalities_)
        if (other.get() != m)
            other->clearMap();
    current_ = m;
    ++keptRevision_;
}

CommandResult RobotRuntime::startLearning(const std::string& modality, const std::string& mode) {
    const auto it = std::find_if(modalities_.begin(), modalities_.end(),
                                 [&](const auto& m) { return m->name() == modality; });
    if (it == modalities_.end()) {
        std::string names;
        for (const auto& m : modalities_)
            names += (names.empty() ? "" : ", ") + std::string(m->name());
        return CommandError{"bad-request",
                            "modality \"" + modality + "\" is not supported (" + names + ")"};
    }
    const auto modes = (*it)->learnModes();
    if (!mode.empty() && std::find(modes.begin(), modes.end(), mode) == modes.end()) {
        std::string names;
        for (const auto m : modes)
            names += (names.empty() ? "\"" : ", \"") + std::string(m) + "\"";
        return CommandError{"bad-request",
                            modality + " learns in mode " + names + ", not \"" + mode + "\""};
    }
    if (const auto refused = (*it)->canLearn())
        return refused;
    if (state_ != RobotState::Idle && state_ != RobotState::Stopped)
        return CommandError{"bad-state",
                            "cannot start learning while " + std::string(toString(state_))};
    learning_ = it->get();
    tourRunning_ = false;
    learning_->startLearning(mode.empty() ? modes.front() : std::string_view(mode));
    state_ = RobotState::Learning;
    return std::nullopt;
}

CommandResult RobotRuntime::mark(const protocol::LearnMark& request, std::uint64_t& ticket) {
    if (state_ != RobotState::Learning)
        return CommandError{"bad-state", "not learning"};
    std::uint64_t accepted = 0; // a refused mark leaves the caller's ticket alone
    if (const auto r = learning_->mark(request, accepted))
        return r;
    ticket = accepted;
    if (learning_->holdsStill())
        teleopAt_ = -1e9; // the robot stands still for what the mark started
    return std::nullopt;
}

std::vector<MarkOutcome> RobotRuntime::takeMarkOutcomes() {
    std::vector<MarkOutcome> out;
    for (const auto& m : modalities_)
        for (auto& o : m->takeMarkOutcomes())
            out.push_back(std::move(o));
    return out;
}

CommandResult RobotRuntime::checkCarry() const {
    if (state_ == RobotState::Navigating)
        return CommandError{"bad-state", "cannot carry the robot while it drives"};
    if (state_ == RobotState::Learning)
        if (auto refused = learning_->checkCarryWhileLearning())
            return refused;
    if (backend_->walking())
        return CommandError{"bad-state", "cannot carry the robot while it walks"};
    return std::nullopt;
}

std::string RobotRuntime::mapId() const {
    return current_ ? current_->mapId() : std::string();
}

std::string RobotRuntime::modality() const {
    const Modality* m = state_ == RobotState::Learning ? learning_ : current_;
    return m ? std::string(m->name()) : std::string();
}

bool RobotRuntime::sweeping() const {
    return state_ == RobotState::Learning && learning_->holdsStill();
}

CommandResult RobotRuntime::teleop(double v, double w) {
    if (state_ != RobotState::Learning && state_ != RobotState::Idle)
        return CommandError{"bad-state",
                            "teleop is refused while " + std::string(toString(state_))};
    if (state_ == RobotState::Learning)
        if (const auto still = learning_->holdsStill())
            return CommandError{"bad-state", "teleop is refused during " + *still};
    if (std::abs(v) > 1.0 || std::abs(w) > 2.0)
        return CommandError{"bad-request", "teleop: |v| <= 1 m/s and |w| <= 2 rad/s"};
    teleopV_ = v, teleopW_ = w, teleopAt_ = backend_->time();
    return std::nullopt;
}

CommandResult RobotRuntime::startTour(const std::vector<std::string>& via) {
    if (state_ != RobotState::Learning)
        return CommandError{"bad-state", "learn.tour needs learning"};
    SimulationFacet* sim = backend_->simulation();
    if (!sim)
        return CommandError{"not-simulated", "learn.tour needs a simulated robot"};
    std::string error;
    if (!sim->startTour(via, error))
        return CommandError{"bad-request", "learn.tour: " + error};
    tourRunning_ = true;
    return std::nullopt;
}

CommandResult RobotRuntime::stopLearning(std::string& mapId) {
    if (state_ != RobotState::Learning)
        return CommandError{"bad-state", "not learning"};
    if (const auto refused = learning_->canStopLearning())
        return refused; // learning goes on
    Modality* learned = std::exchange(learning_, nullptr);
    tourRunning_ = false;
    state_ = RobotState::Idle;
    if (const auto failed = learned->stopLearning(mapId))
        return failed;
    makeCurrent(learned); // one current map: missions and map.get now use this one
    return std::nullopt;
}

void RobotRuntime::leaveCurrentMap() {
    if (active_)
        finishMission({protocol::MissionState::Aborted, "the map was replaced"});
    if (learning_) {
        learning_->abandonLearning();
        learning_ = nullptr;
    }
    backend_->stopWalk();
    tourRunning_ = false;
    state_ = RobotState::Idle;
}

CommandResult RobotRuntime::setPose(const Pose2& pose) {
    if (state_ == RobotState::Navigating || state_ == RobotState::Learning)
        return CommandError{"bad-state",
                            "cannot set the pose while " + std::string(toString(state_))};
    estimator_.setPose(pose);
    return std::nullopt;
}

CommandResult RobotRuntime::uploadMission(const std::string& missionJson, const std::string& sha256,
                                          std::string& missionId) {
    // The protocol's own check: one place says what a good checksum is.
    if (const auto bad = protocol::verifyMissionUpload(missionJson, sha256))
        return CommandError{bad->code, bad->message};
    nlohmann::ordered_json doc;
    try {
        doc = parseOrderedJsonText(missionJson, "mission_json");
    } catch (const InputError& e) {
        return CommandError{"bad-mission", e.what()};
    }
    // The modality whose format the document claims; else the first, whose parser says why.
    Modality* owner = modalities_.front().get();
    for (const auto& m : modalities_)
        if (m->readsMission(doc)) {
            owner = m.get();
            break;
        }
    const std::string id = "m" + std::to_string(nextMission_);
    if (const auto refused = owner->uploadMission(doc, id))
        return refused;
    ++nextMission_;
    ++keptRevision_;
    missionId = id;
    // Oldest first (by number); the running or paused mission stays.
    const std::vector<std::string> ids = missionIds();
    const auto keep = static_cast<std::size_t>(std::max(1, config_.max_stored_missions));
    std::size_t excess = ids.size() > keep ? ids.size() - keep : 0;
    for (const std::string& old : ids) {
        if (excess == 0)
            break;
        if (old == activeMission_)
            continue;
        if (Modality* m = missionOwner(old))
            m->dropMission(old);
        --excess;
    }
    return std::nullopt;
}

namespace {
// The number of mission id "m<N>", 0 when it has another shape.
int missionNumber(const std::string& id) {
    if (id.size() < 2 || id[0] != 'm' ||
        !std::all_of(id.begin() + 1, id.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
        id.size() > 10)
        return 0;
    return std::stoi(id.substr(1));
}
} // namespace

std::vector<std::string> RobotRuntime::missionIds() const {
    std::vector<std::string> ids = current_ ? current_->missionIds() : std::vector<std::string>{};
    std::sort(ids.begin(), ids.end(), [](const std::string& a, const std::string& b) {
        return missionNumber(a) < missionNumber(b);
    });
    return ids;
}

void RobotRuntime::restoreMap(const std::string& name, const protocol::MapGetReply& saved) {
    Modality* m = findModality(name);
    if (!m)
        throw InputError("saved state", "/modality", "no modality named \"" + name + "\"");
    leaveCurrentMap();
    m->restoreMap(saved); // throws before anything changed
    makeCurrent(m);
}

void RobotRuntime::restoreMission(const std::string& id, const nlohmann::ordered_json& doc) {
    const int number = missionNumber(id);
    if (number == 0)
        throw InputError("saved state", "/missions", "mission id \"" + id + "\" is not m<N>");
    if (!current_)
        throw InputError("saved state", "/missions",
                         "mission " + id + ": there is no map to store it on");
    if (missionOwner(id))
        throw InputError("saved state", "/missions", "mission " + id + " is stored twice");
    if (!current_->readsMission(doc))
        throw InputError("saved state", "/missions",
                         "mission " + id + " is not a " + std::string(current_->name()) +
                             " mission");
    if (const auto refused = current_->uploadMission(doc, id))
        throw InputError("saved state", "/missions", "mission " + id + ": " + refused->message);
    nextMission_ = std::max(nextMission_, number + 1);
    ++keptRevision_;
}

Modality* RobotRuntime::missionOwner(const std::string& id) const {
    for (const auto& m : modalities_)
        if (m->hasMission(id))
            return m.get();
    return nullptr;
}

CommandResult RobotRuntime::missionText(const std::string& missionId, std::string& text) const {
    const Modality* owner = missionOwner(missionId);
    const auto doc = owner ? owner->missionDocument(missionId) : std::nullopt;
    if (!doc)
        return CommandError{"unknown-mission", "no mission \"" + missionId + "\""};
    text = doc->dump();
    return std::nullopt;
}

CommandResult RobotRuntime::startMission(const std::string& missionId) {
    Modality* owner = missionOwner(missionId);
    if (!owner)
        return CommandError{"unknown-mission", "no mission \"" + missionId + "\""};
    if (state_ != RobotState::Idle && state_ != RobotState::Stopped)
        return CommandError{"bad-state",
                            "cannot start a mission while " + std::string(toString(state_))};
    if (const auto refused = owner->startMission(missionId))
        return refused;
    active_ = owner;
    activeMission_ = missionId;
    corrections_ = 0;
    state_ = RobotState::Navigating;
    events_.push_back(
        protocol::MissionEvent{missionId, protocol::MissionState::Running, "", std::nullopt});
    return std::nullopt;
}

CommandResult RobotRuntime::pause() {
    if (state_ != RobotState::Navigating)
        return CommandError{"bad-state", "no mission is running"};
    state_ = RobotState::Paused;
    active_->pauseNavigation();
    return std::nullopt;
}

CommandResult RobotRuntime::resume() {
    if (state_ != RobotState::Paused)
        return CommandError{"bad-state", "no mission is paused"};
    state_ = RobotState::Navigating;
    return std::nullopt;
}

CommandResult RobotRuntime::abort() {
    if (state_ != RobotState::Navigating && state_ != RobotState::Paused)
        return CommandError{"bad-state", "no mission to abort"};
    finishMission({protocol::MissionState::Aborted, "aborted by the operator"});
    return std::nullopt;
}

void RobotRuntime::estop() {
    if (active_)
        finishMission({protocol::MissionState::Aborted, "emergency stop"});
    backend_->stopWalk();
    tourRunning_ = false;
    teleopAt_ = -1e9;
    if (state_ == RobotState::Learning) {
        learning_->abandonLearning();
        learning_ = nullptr;
        host_.log("warning", "emergency stop: learning abandoned");
    }
    state_ = RobotState::Stopped;
}

void RobotRuntime::controllerLost() {
    if (state_ == RobotState::Navigating || state_ == RobotState::Paused) {
        finishMission({protocol::MissionState::Aborted, "controller disconnected"});
        state_ = RobotState::Stopped;
    }
    teleopAt_ = -1e9;
    tourRunning_ = false;
}

Telemetry RobotRuntime::telemetry() const {
    Telemetry t;
    t.t = backend_->time();
    t.state = state_;
    t.pose = estimator_.pose();
    t.v = lastV_, t.w = lastW_;
    t.mission_id = activeMission_;
    t.corrections = corrections_;
    if (const SimulationFacet* sim = backend_->simulation())
        t.truth_pose = sim->truePose();
    const bool learning = state_ == RobotState::Learning;
    if (const Modality* m = learning ? learning_ : current_)
        m->fillTelemetry(t, learning);
    return t;
}

} // namespace waymark
