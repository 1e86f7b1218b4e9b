#include "robot/topo_modality.hpp"

#include "base/input_error.hpp"
#include "protocol/learn_events.hpp"
#include "topo/topo_map_io.hpp"

#include <algorithm>
#include <cmath>

namespace waymark {

CommandResult TopoModality::canLearn() const {
    if (!host_.backend.depthCamera())
        return CommandError{"unsupported",
                            "topological learning needs a depth camera; this robot has none"};
    return std::nullopt;
}

void TopoModality::startLearning(std::string_view) {
    explorer_ = std::make_unique<TopoExplorer>(host_.config.topo.explorer);
    exploreFrom_ = host_.travelled;
    exploredAll_ = false;
    log_.clear();
    driver_ = CorridorDriver(host_.config.topo.driver);
    driver_.start(host_.backend.odometry());
    nextFrame_ = host_.backend.time();
    host_.log("info", "exploring: topological learning started");
}

std::optional<CorridorObservation> TopoModality::look() {
    const double now = host_.backend.time();
    if (now + 1e-9 < nextFrame_)
        return std::nullopt;
    nextFrame_ = now + host_.config.topo.depth_period;
    const CameraIntrinsics* cam = host_.backend.depthCamera();
    const int band = host_.config.topo.observation.curve.band_rows;
    const int first = int(std::lround(cam->cy)) - band / 2;
    const DepthFrame frame = host_.backend.captureDepth(first, band);
    if (frame.depth.empty())
        return std::nullopt;
    ObservationParams params = host_.config.topo.observation;
    params.corridor_half_width = driver_.corridorHalfWidth();
    return observeCorridor(frame, params);
}

std::optional<std::pair<double, double>> TopoModality::learningDrive() {
    if (!explorer_)
        return std::nullopt;
    if (exploredAll_)
        return std::make_pair(0.0, 0.0);
    if (host_.travelled - exploreFrom_ >= host_.config.topo.max_explore_m) {
        exploredAll_ = true;
        host_.events.push_back(protocol::learnEvent(protocol::kLearnExplorationLimit));
        host_.log("warning", "exploration stopped at its distance limit");
        return std::make_pair(0.0, 0.0);
    }
    const auto seen = look();
    auto cmd = driver_.step(host_.backend.odometry(), seen ? &*seen : nullptr);
    if (const auto a = driver_.takeArrival()) {
        const TurnAction act = explorer_->arrive(a->type, a->length, a->odometry.t);
        log_.push_back({host_.backend.time(), a->type, a->length, act,
                        driver_.classifier().observations(), a->odometry,
                        explorer_->currentNode()});
        host_.events.push_back(protocol::learnEvent(protocol::LearnedJunction{
            std::int64_t(log_.size()), std::string(corridorTypeName(a->type)),
            std::string(turnActionName(act)), std::int64_t(explorer_->map().nodes.size()),
            std::int64_t(explorer_->closures().size())}));
        const bool far = host_.travelled - exploreFrom_ >= host_.config.topo.max_explore_m;
        if (explorer_->complete() || far) {
            exploredAll_ = true;
            host_.events.push_back(protocol::learnEvent(explorer_->complete()
                                                            ? protocol::kLearnExplored
                                                            : protocol::kLearnExplorationLimit));
            host_.log("info", explorer_->complete()
                                  ? "exploration complete: every corridor explored"
                                  : "exploration stopped at its distance limit");
            return std::make_pair(0.0, 0.0);
        }
        driver_.act(act);
        cmd = {0.0, 0.0};
    }
    return cmd;
}

CommandResult TopoModality::mark(const protocol::LearnMark& request, std::uint64_t& ticket) {
    (void)request, (void)ticket;
    // Exploration needs no operator; junctions are named on the learned map (the studio).
    return CommandError{"bad-request", "topological learning takes no learn.mark: the robot "
                                       "explores by itself; name junctions on the learned map"};
}

CommandResult TopoModality::stopLearning(std::string& mapId) {
    if (!explorer_ || explorer_->map().nodes.empty()) {
        explorer_.reset();
        return CommandError{"learning-failed",
                            "no junction was reached: the topological map is empty"};
    }
    TopoMap m = explorer_->finishedMap();
    mapId = "topo-" + std::to_string(++mapCount_);
    if (!explorer_->complete())
        host_.log("warning", "the topological map has unexplored corridors (" +
                                 std::to_string(explorer_->map().openStubs()) + " stubs)");
    // The robot still stands where exploration left it, but the finished map is renumbered.
    known_.reset();
    map_ = std::move(m);
    mapId_ = mapId;
    explorer_.reset();
    missions_.clear();
    return std::nullopt;
}

void TopoModality::abandonLearning() {
    explorer_.reset();
    driver_.halt();
}

std::optional<protocol::MapGetReply> TopoModality::mapReply() const {
    if (!map_)
        return std::nullopt;
    protocol::MapGetReply r;
    r.topo_map = topoMapToJson(*map_, mapId_);
    return r;
}

void TopoModality::restoreMap(const protocol::MapGetReply& saved) {
    if (saved.topo_map.is_null())
        throw InputError("saved map", "", "not a topological map (topo)");
    std::string id;
    TopoMap map = parseTopoMap(saved.topo_map, "the saved topological map", id);
    // The next map learned must not take the restored one's id ("topo-N").
    if (id.rfind("topo-", 0) == 0 && id.size() > 5 && id.size() < 15 &&
        std::all_of(id.begin() + 5, id.end(), [](char c) { return c >= '0' && c <= '9'; }))
        mapCount_ = std::max(mapCount_, std::stoi(id.substr(5)));
    setMap(std::move(map), std::move(id));
}

void TopoModality::clearMap() {
    map_.reset();
    mapId_.clear();
    missions_.clear();
    known_.reset();
}

void TopoModality::setMap(TopoMap map, std::string id) {
    map_ = std::move(map);
    mapId_ = std::move(id);
    missions_.clear();
    known_.reset();
}

bool TopoModality::readsMission(const nlohmann::ordered_json& doc) const {
    return isTopoMission(doc);
}

CommandResult TopoModality::uploadMission(const nlohmann::ordered_json& doc,
                                          const std::string& id) {
    TopoMission m;
    try {
        m = parseTopoMission(doc, "mission");
    } catch (const InputError& e) {
        return CommandError{"bad-mission", e.what()};
    }
    if (!map_)
        return CommandError{"no-map", "the robot has no topological map"};
    if (m.map_id != mapId_)
        return CommandError{"map-mismatch", "the mission is for map \"" + m.map_id +
                                                "\" but the robot's map is \"" + mapId_ + "\""};
    if (m.destination) {
        std::string error;
        if (!findDestination(*map_, m.destination->node, m.destination->toward,
                             m.destination->distance, error))
            return CommandError{"bad-mission", "destination: " + error};
    }
    missions_[id] = m;
    return std::nullopt;
}

std::optional<nlohmann::ordered_json> TopoModality::missionDocument(const std::string& id) const {
    const auto it = missions_.find(id);
    if (it == missions_.end())
        return std::nullopt;
    return topoMissionToJson(it->second);
}

CommandResult TopoModality::startMission(const std::string& id) {
    const TopoMission& m = missions_.at(id);
    goal_.reset();
    if (m.destination) {
        std::string error;
        goal_ = findDestination(*map_, m.destination->node, m.destination->toward,
                                m.destination->distance, error);
        if (!goal_)
            return CommandError{"bad-mission", error};
    }
    running_ = id;
    arrivals_ = 0;
    localizedAfter_ = known_ ? 0 : -1;
    onGoalBranch_ = false;
    failure_.clear();
    log_.clear();
    if (!known_)
        belief_ = TopoBelief(host_.config.topo.explorer.model), belief_.reset(map_->states());
    driver_ = CorridorDriver(host_.config.topo.driver);
    driver_.start(host_.backend.odometry());
    nextFrame_ = host_.backend.time();
    return std::nullopt;
}

TurnAction TopoModality::navigateAt(const JunctionArrival& a, std::optional<double>& stopAfter,
                                    std::string& failure) {
    ++arrivals_;
    const auto pick = [&](CorridorType type) {
        std::vector<TurnAction> ways;
        for (TurnAction t : {TurnAction::Left, TurnAction::Forward, TurnAction::Right})
            if (typeAllows(type, t))
                ways.push_back(t);
        if (ways.empty())
            return TurnAction::Back;
        return ways[std::uniform_int_distribution<size_t>(0, ways.size() - 1)(rng_)];
    };
    if (!known_) {
        // Markov localisation (§IV-C): the belief over the map's states, updated per junction.
        belief_.observe(*map_, a.type, a.length);
        if (belief_.allZero()) {
            host_.log("warning", "no state of the map explains the junctions seen; starting over");
            belief_.reset(map_->states());
            belief_.observe(*map_, a.type, std::numeric_limits<double>::quiet_NaN());
        }
        if (const auto d = belief_.decided(1)) {
            known_ = belief_.hypotheses()[*d].now;
            localizedAfter_ = arrivals_;
            host_.log("info", "localised at " + map_->label(map_->headNode(*known_)) + " after " +
                                  std::to_string(arrivals_) + " junctions");
        } else {
            if (arrivals_ >= host_.config.topo.max_localize_junctions)
                failure = "not localised after " + std::to_string(arrivals_) + " junctions";
            const TurnAction t = pick(a.type);
            belief_.act(*map_, t);
            return t;
        }
    } else if (map_->typeSeen(map_->headNode(*known_), map_->arrivalHeading(*known_)) != a.type) {
        host_.log("warning", "junction " + map_->label(map_->headNode(*known_)) + " looks like " +
                                 corridorTypeName(a.type) + " here; the map says otherwise");
    }
    if (!goal_) {
        failure.clear();
        stopAfter = 0.0; // localisation only: done here
        return TurnAction::Forward;
    }
    const auto route = planRoute(*map_, *known_, *goal_);
    if (!route || route->empty()) {
        failure = "no way to the destination from " + map_->label(map_->headNode(*known_));
        return TurnAction::Forward;
    }
    const TurnAction t = route->front();
    const int node = map_->headNode(*known_);
    if (node == goal_->node && turnedHeading(map_->arrivalHeading(*known_), t) == goal_->port) {
        stopAfter = goal_->distance;
        onGoalBranch_ = true;
    }
    if (const auto next = map_->transition(*known_, t))
        known_ = *next;
    return t;
}

std::pair<double, double> TopoModality::control() {
    if (driver_.done())
        return {0.0, 0.0};
    const auto seen = look();
    auto cmd = driver_.step(host_.backend.odometry(), seen ? &*seen : nullptr);
    if (const auto a = driver_.takeArrival()) {
        std::optional<double> stopAfter;
        const TurnAction t = navigateAt(*a, stopAfter, failure_);
        log_.push_back({host_.backend.time(), a->type, a->length, t,
                        driver_.classifier().observations(), a->odometry});
        if (!failure_.empty()) {
            driver_.halt();
        } else if (!goal_ && known_) {
            driver_.halt(); // localised: the mission is done
        } else {
            driver_.act(t, stopAfter);
        }
        cmd = {0.0, 0.0};
    }
    return cmd;
}

std::optional<MissionEnd> TopoModality::tickNavigating() {
    if (!failure_.empty())
        return MissionEnd{protocol::MissionState::Failed, failure_};
    if (driver_.done())
        return MissionEnd{protocol::MissionState::Done, ""};
    return std::nullopt;
}

void TopoModality::endMission() {
    running_.clear();
    driver_.halt();
}

void TopoModality::fillTelemetry(Telemetry& t, bool learning) const {
    t.step = log_.size();
    if (!learning && map_ && !running_.empty()) {
        protocol::TopoTelemetry topo;
        if (known_) {
            topo.state = protocol::TopoWireState{known_->branch, known_->toward};
        } else {
            const auto b = belief_.beliefs();
            std::vector<size_t> order;
            for (size_t i = 0; i < b.size(); ++i)
                if (b[i] > 0)
                    order.push_back(i);
            std::sort(order.begin(), order.end(), [&](size_t x, size_t y) { return b[x] > b[y]; });
            for (size_t k = 0; k < order.size() && k < 8; ++k) {
                const TopoState& s = belief_.hypotheses()[order[k]].now;
                topo.belief.emplace_back(protocol::TopoWireState{s.branch, s.toward}, b[order[k]]);
            }
        }
        t.topo = topo;
    }
    if (goal_ && onGoalBranch_)
        t.progress = 1.0;
}

} // namespace waymark
