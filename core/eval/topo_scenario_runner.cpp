#include "eval/topo_scenario_runner.hpp"

#include "base/sha256.hpp"
#include "protocol/learn_events.hpp"
#include "robot/robot_runtime.hpp"
#include "robot/topo_modality.hpp"
#include "sim/corridor_graph.hpp"
#include "sim/corridor_topology.hpp"
#include "sim/corridor_walls.hpp"
#include "sim/sim_backend.hpp"
#include "topo/topo_mission.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace waymark {
namespace {

using Json = nlohmann::ordered_json;

// The true topological node nearest to `p` within `radius` m, -1 when none.
int trueNodeAt(const TruthTopology& truth, const World& world, const Eigen::Vector2d& p,
               double radius) {
    int best = -1;
    double bestD = radius;
    for (size_t i = 0; i < truth.nodes.size(); ++i) {
        const double d = (world.nodes.at(truth.nodes[i].name) - p).norm();
        if (d < bestD)
            best = int(i), bestD = d;
    }
    return best;
}

Pose2 startPose(const World& world, const TopoStart& s) {
    const Eigen::Vector2d a = world.nodes.at(s.start), b = world.nodes.at(s.toward);
    return Pose2(a, std::atan2((b - a).y(), (b - a).x()));
}

// The robot's true distance to the walls and to the obstacles, minimum over a run (evaluation:
// it reads the simulator's truth). A contact is the body (radius kBodyRadius) touching one.
constexpr double kBodyRadius = 0.25;
struct ClearanceMeter {
    std::vector<WallSegment> walls, obstacles;
    double wall = std::numeric_limits<double>::infinity(), obstacle = wall;
    int contacts = 0;
    bool touching = false;

    static double nearest(const std::vector<WallSegment>& segs, const Eigen::Vector2d& p) {
        double d = std::numeric_limits<double>::infinity();
        for (const WallSegment& s : segs) {
            const Eigen::Vector2d ab = s.b - s.a;
            const double t =
                std::clamp((p - s.a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
            d = std::min(d, (s.a + t * ab - p).norm());
        }
        return d;
    }
    Json where = Json::array(); // each contact: when, where, with what
    void sample(const Eigen::Vector2d& p, double t) {
        const double w = nearest(walls, p), o = nearest(obstacles, p);
        wall = std::min(wall, w);
        obstacle = std::min(obstacle, o);
        const bool now = std::min(w, o) < kBodyRadius;
        if (now && !touching) {
            ++contacts;
            where.push_back(
                {{"t", t}, {"x", p.x()}, {"y", p.y()}, {"with", o < w ? "obstacle" : "wall"}});
        }
        touching = now;
    }
};

// Ticks until the mission ends (done, failed) or `limit` s of robot time pass.
protocol::MissionState runMission(RobotRuntime& rt, double limit, std::string& reason,
                                  const std::function<void()>& afterTick) {
    const double until = rt.time() + limit;
    while (rt.time() < until) {
        rt.tick();
        afterTick();
        for (const auto& e : rt.takeEvents())
            if (const auto* m = std::get_if<protocol::MissionEvent>(&e);
                m && (m->state == protocol::MissionState::Done ||
                      m->state == protocol::MissionState::Failed ||
                      m->state == protocol::MissionState::Aborted)) {
                reason = m->reason;
                return m->state;
            }
    }
    rt.abort();
    reason = "no end after " + std::to_string(int(limit)) + " s";
    return protocol::MissionState::Aborted;
}

} // namespace

TopoRunOutput runTopoScenario(const Scenario& scenario,
                              const std::function<void(const std::string&)>& progress) {
    if (!scenario.topo)
        throw std::invalid_argument("not a topological scenario");
    const TopoSpec& spec = *scenario.topo;
    const World& world = scenario.world;
    const TruthTopology truth = corridorTopology(world);
    const auto say = [&](const std::string& m) {
        if (progress)
            progress(m);
    };

    RuntimeConfig config;
    config.seed = scenario.seed;
    config.topo.explorer.seed = scenario.seed;
    config.topo.explorer.model.fuse = spec.fuse_lengths;
    config.topo.explorer.model.heading = spec.fuse_lengths;
    config.topo.max_explore_m = spec.max_distance_m;
    config.topo.driver.line.speed = scenario.robot.speed;
    auto backend = std::make_unique<SimBackend>(scenario, scenario.seed);
    SimBackend* sim = backend.get();
    RobotRuntime rt(std::move(backend), config);
    TopoModality* topo = &rt.modality<TopoModality>();
    ClearanceMeter clearance;
    clearance.walls = corridorWalls(world);
    {
        World boxes;
        boxes.obstacles = world.obstacles;
        clearance.obstacles = worldWalls(boxes);
    }
    // Where the robot truly was at each junction stop the modality logged (the log restarts
    // with each mission).
    std::vector<Eigen::Vector2d> stopTruth;
    const auto measure = [&] {
        clearance.sample(sim->truePose().t, rt.time());
        const size_t n = topo->junctions().size();
        if (n < stopTruth.size())
            stopTruth.clear();
        while (stopTruth.size() < n)
            stopTruth.push_back(sim->truePose().t);
    };

    // --- Exploration.
    say("exploring from " + spec.explore.start + " toward " + spec.explore.toward);
    if (const auto r = rt.startLearning("topo"))
        throw std::invalid_argument(r->message);
    const double startDist = sim->distanceTravelled();
    const double limit = 2.5 * spec.max_distance_m / std::max(0.05, scenario.robot.speed) + 600;
    bool ended = false;
    // Junctions driven through without a stop: passes classified as a straight corridor.
    // (A stop counts for the junction whose region the robot leaves next: the estimated centre
    // may fall short of the true one. The start's own region is left without a stop.)
    const double nodeRadius = 0.5 * world.corridor_width;
    Json missedAt = Json::array();
    int inside = trueNodeAt(truth, world, sim->truePose().t, nodeRadius);
    bool startRegion = inside >= 0;
    size_t stopsAtExit = 0;
    while (!ended && rt.time() < limit) {
        rt.tick();
        measure();
        const int here = trueNodeAt(truth, world, sim->truePose().t, nodeRadius);
        if (here != inside) {
            if (inside >= 0) {
                const size_t stops = topo->junctions().size();
                if (!startRegion && stops == stopsAtExit)
                    missedAt.push_back(
                        {{"t", rt.time()}, {"node", truth.nodes[size_t(inside)].name}});
                stopsAtExit = stops;
                startRegion = false;
            }
            inside = here;
        }
        for (const auto& e : rt.takeEvents())
            if (const auto* l = std::get_if<protocol::LearnEvent>(&e))
                ended = ended || l->state == protocol::kLearnExplored ||
                        l->state == protocol::kLearnExplorationLimit;
    }
    const TopoExplorer& ex = *topo->explorer();
    const std::vector<TopoJunctionLog> log = topo->junctions();
    const std::vector<LoopClosure> closures = ex.closures();
    const bool complete = ex.complete();

    // Classification against the truth: the true type at each junction the robot stopped at.
    Json confusion = Json::array();
    std::vector<std::vector<int>> conf(8, std::vector<int>(8, 0));
    int correct = 0, spurious = 0, doorFalse = 0;
    double observations = 0;
    std::map<int, int> trueOf;   // explorer node -> true node
    Json passes = Json::array(); // each stop: what was seen, where the robot truly was
    for (const TopoJunctionLog& j : log) {
        const Pose2 p = sim->truePoseAt(j.t);
        const int tn = trueNodeAt(truth, world, p.t, 0.5 * world.corridor_width + 0.6);
        observations += j.observations;
        const int th = axisDirection({std::cos(p.theta), std::sin(p.theta)});
        passes.push_back(
            {{"t", j.t},
             {"seen", corridorTypeName(j.type)},
             {"truth",
              tn < 0 ? Json(nullptr) : Json(corridorTypeName(truth.asMap().typeSeen(tn, th)))},
             {"node", tn < 0 ? Json(nullptr) : Json(truth.nodes[size_t(tn)].name)},
             {"x", p.x()},
             {"y", p.y()},
             {"action", turnActionName(j.action)},
             {"observations", j.observations}});
        if (tn < 0) {
            ++spurious;
            for (const WorldDoor& d : world.doors) {
                const Eigen::Vector2d a = world.nodes.at(d.from), b = world.nodes.at(d.to);
                const Eigen::Vector2d at = a + d.at * (b - a).normalized();
                doorFalse += (at - p.t).norm() < 2.0 ? 1 : 0;
            }
            continue;
        }
        trueOf.emplace(j.node, tn);
        const int heading = axisDirection({std::cos(p.theta), std::sin(p.theta)});
        const CorridorType want = truth.asMap().typeSeen(tn, heading);
        conf[size_t(want)][size_t(j.type)] += 1;
        correct += want == j.type ? 1 : 0;
    }
    for (const auto& row : conf)
        confusion.push_back(row);
    int falseClosures = 0;
    for (const LoopClosure& c : closures) {
        const auto a = trueOf.find(c.tentative), b = trueOf.find(c.into);
        if (a == trueOf.end() || b == trueOf.end() || a->second != b->second)
            ++falseClosures;
    }

    std::string mapId;
    if (const auto r = rt.stopLearning(mapId))
        throw std::invalid_argument("exploration found no map: " + r->message);
    TopoRunOutput out;
    out.map = *topo->map();
    out.map_id = mapId;
    std::vector<int> toTruth;
    const bool iso = isomorphicMaps(out.map, truth.asMap(), &toTruth);
    // The operator names each junction after the building's plan (truth, evaluation only).
    if (iso)
        for (size_t i = 0; i < out.map.nodes.size(); ++i)
            out.map.nodes[i].name = truth.nodes[size_t(toTruth[i])].name;
    rt.installMap<TopoModality>(out.map, mapId);

    Json report;
    report["format"] = "waymark-topo-report";
    report["version"] = 1;
    report["scenario"] = scenario.name;
    report["seed"] = scenario.seed;
    report["rule"] = spec.fuse_lengths ? "types+lengths+turns" : "types (paper)";
    report["classification"] = {
        {"passes", log.size() - size_t(spurious)},
        {"correct", correct},
        {"spurious", spurious},
        {"missed", missedAt.size()},
        {"missed_at", missedAt},
        {"confusion", confusion},
        {"mean_observations", log.empty() ? 0.0 : observations / log.size()},
        {"door_false_outlets", doorFalse},
        {"stops", passes}};
    report["map"] = {{"nodes", out.map.nodes.size()},
                     {"branches", out.map.branchCount()},
                     {"true_nodes", truth.nodes.size()},
                     {"true_branches", truth.branches.size()},
                     {"complete", complete},
                     {"isomorphic_to_truth", iso},
                     {"loop_closures", closures.size()},
                     {"false_closures", falseClosures},
                     {"distance_m", sim->distanceTravelled() - startDist},
                     {"duration_s", rt.time()}};
    say("explored: " + std::to_string(out.map.nodes.size()) + " nodes, " +
        std::to_string(closures.size()) + " loop closures" +
        (iso ? ", as built" : ", NOT as built"));

    // Index of the learned node for a world node (when the map is the truth's).
    const auto learned = [&](const std::string& name) -> int {
        if (!iso)
            return -1;
        const int t = truth.find(name);
        for (size_t i = 0; i < toTruth.size(); ++i)
            if (toTruth[i] == t)
                return int(i);
        return -1;
    };

    // --- Kidnapped starts: carried, then a localisation-only mission.
    Json loc = Json::array();
    for (const TopoStart& s : spec.localize) {
        say("localising from " + s.start + " toward " + s.toward);
        sim->place(startPose(world, s));
        rt.robotCarried();
        TopoMission m{mapId, std::nullopt};
        Json row = {{"name", s.name}};
        std::string missionId;
        const std::string text = topoMissionToJson(m).dump();
        if (const auto r = rt.uploadMission(text, sha256Hex(text), missionId)) {
            row["error"] = r->message;
            loc.push_back(row);
            continue;
        }
        std::string reason;
        if (const auto r = rt.startMission(missionId)) {
            row["error"] = r->message;
            loc.push_back(row);
            continue;
        }
        const auto end = runMission(rt, 3600, reason, measure);
        const int junctions = topo->junctionsToLocalize();
        bool right = false;
        if (topo->state() && iso) {
            const int tn = trueNodeAt(truth, world, sim->truePose().t, 2.5);
            // The robot stops at the junction it localised at: its state heads there.
            right = tn >= 0 && toTruth[size_t(topo->map()->headNode(*topo->state()))] == tn;
        }
        row["junctions_to_localize"] = junctions;
        row["correct"] = end == protocol::MissionState::Done && right;
        if (!reason.empty())
            row["reason"] = reason;
        loc.push_back(row);
    }
    report["localization"] = loc;

    // --- Tasks.
    Json tasks = Json::array();
    for (const TopoTask& task : spec.tasks) {
        say("task " + task.name);
        Json row = {{"name", task.name}};
        // The place on the learned map: the branch from `to` in the direction of `to_toward`.
        const int tTo = truth.find(task.to);
        const int port = axisDirection(world.nodes.at(task.to_toward) - world.nodes.at(task.to));
        if (tTo < 0 || !iso) {
            row["reached"] = false;
            row["error"] = !iso ? "the learned map is not the building's; no place to send it"
                                : "\"" + task.to + "\" is no junction";
            tasks.push_back(row);
            continue;
        }
        const TruthTopology::Branch& tb =
            truth.branches[size_t(truth.nodes[size_t(tTo)].ports[size_t(port)])];
        const int tFar =
            tb.ends[0].node == tTo && tb.ends[0].port == port ? tb.ends[1].node : tb.ends[0].node;
        TopoMission m{mapId, TopoPlace{out.map.label(learned(task.to)),
                                       out.map.label(learned(truth.nodes[size_t(tFar)].name)),
                                       task.distance}};
        const Eigen::Vector2d a = world.nodes.at(task.to), b = world.nodes.at(task.to_toward);
        const Eigen::Vector2d goal = a + task.distance * (b - a).normalized();
        sim->place(startPose(world, task.from));
        rt.robotCarried();
        const std::string text = topoMissionToJson(m).dump();
        std::string missionId, reason;
        const double t0 = rt.time(), d0 = sim->distanceTravelled();
        CommandResult r = rt.uploadMission(text, sha256Hex(text), missionId);
        if (!r)
            r = rt.startMission(missionId);
        if (r) {
            row["reached"] = false;
            row["error"] = r->message;
            tasks.push_back(row);
            continue;
        }
        const auto end = runMission(rt, 3600, reason, measure);
        const double err = (sim->truePose().t - goal).norm();
        std::string types;
        Json stops = Json::array();
        for (size_t k = 0; k < topo->junctions().size(); ++k) {
            const TopoJunctionLog& j = topo->junctions()[k];
            types += (types.empty() ? "" : " ") + corridorTypeName(j.type);
            if (k < stopTruth.size())
                stops.push_back({{"seen", corridorTypeName(j.type)},
                                 {"x", stopTruth[k].x()},
                                 {"y", stopTruth[k].y()}});
        }
        row["reached"] = end == protocol::MissionState::Done && err < 1.0;
        row["duration_s"] = rt.time() - t0;
        row["path_m"] = sim->distanceTravelled() - d0;
        row["final_error_m"] = err;
        row["types_seen"] = types;
        row["stops"] = stops; // true positions of its junction stops
        row["junctions_to_localize"] = topo->junctionsToLocalize();
        if (!reason.empty())
            row["reason"] = reason;
        tasks.push_back(row);
    }
    report["tasks"] = tasks;
    const auto metres = [](double d) { return std::isfinite(d) ? Json(d) : Json(nullptr); };
    report["safety"] = {{"body_radius_m", kBodyRadius},
                        {"min_wall_clearance_m", metres(clearance.wall)},
                        {"min_obstacle_clearance_m", metres(clearance.obstacle)},
                        {"contacts", clearance.contacts},
                        {"contacts_at", clearance.where}};
    out.report = report;
    return out;
}

} // namespace waymark
