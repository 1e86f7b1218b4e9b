#include "eval/markers_scenario_runner.hpp"

#include "base/sha256.hpp"
#include "eval/shortest_walk.hpp"
#include "markers/marker_mission.hpp"
#include "markers/marker_navigation.hpp"
#include "protocol/learn_events.hpp"
#include "robot/markers_modality.hpp"
#include "robot/robot_runtime.hpp"
#include "sim/code_placement_world.hpp"
#include "sim/corridor_walls.hpp"
#include "sim/scenario_runtime_config.hpp"
#include "sim/sim_backend.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <variant>

namespace waymark {

namespace {

using Json = nlohmann::ordered_json;

// One simulated humanoid running the daemon's runtime: the runner sends it what a studio would
// (learn.mark, mission.upload, mission.start), and reads ground truth from the backend alone.
struct SimRobot {
    SimBackend* sim = nullptr;
    std::unique_ptr<RobotRuntime> runtime;
};

SimRobot makeRobot(const Scenario& scenario, unsigned seed, size_t wear) {
    auto backend = std::make_unique<SimBackend>(scenario, seed, CeilingCameraSpec{}, wear);
    SimRobot r;
    r.sim = backend.get();
    RuntimeConfig config = runtimeConfigFor(scenario);
    config.seed = seed;
    r.runtime = std::make_unique<RobotRuntime>(std::move(backend), config);
    return r;
}

void require(const CommandResult& refused, const std::string& what) {
    if (refused)
        throw std::runtime_error(what + ": " + refused->message);
}

// Carries the robot to `pose` as sim.place does: the runtime's carry rule first.
void carry(SimRobot& robot, const Pose2& pose) {
    require(robot.runtime->checkCarry(), "carrying the robot");
    robot.sim->place(pose);
}

// Sweeps the head at observation point `point` (learn.mark); returns the reply of the sweep.
protocol::LearnMarkReply learnPoint(SimRobot& robot, const ObservationPointSpec& point,
                                    const MarkersProgressFn& say) {
    RobotRuntime& rt = *robot.runtime;
    carry(robot, point.pose);
    protocol::LearnMark request;
    request.observation_point = point.name;
    std::uint64_t ticket = 0;
    require(rt.mark(request, ticket), "learn.mark at " + point.name);
    // A sweep takes a few hundred images at most; a day of robot time means it is stuck.
    const double limit = rt.time() + 86400.0;
    while (rt.time() < limit) {
        rt.tick();
        for (const RuntimeEvent& event : rt.takeEvents())
            if (const auto* log = std::get_if<protocol::LogEvent>(&event);
                log && say && log->level == protocol::LogLevel::Warning)
                say("  robot: " + log->message); // e.g. a point that joins no earlier one
        for (MarkOutcome& o : rt.takeMarkOutcomes())
            if (o.ticket == ticket) {
                require(o.error, "head sweep at " + point.name);
                return std::move(o.reply);
            }
    }
    throw std::runtime_error("the head sweep at " + point.name + " did not end");
}

// One observation point as the learning reply described it.
Json pointReport(const protocol::LearnMarkReply& reply) {
    Json codes = Json::array();
    for (const auto& c : reply.codes)
        codes.push_back(c);
    return {{"name", reply.observation_point},
            {"codes", codes},
            {"rejected", reply.rejected.size()},
            {"added", reply.added},
            {"global_maps", reply.global_maps}};
}

// Lets the robot learn on its own (learn.start mode "auto") from `start` until it reports
// "explored"; returns the points it made, in order, and why it stopped ("" when explored).
Json learnAutomatically(SimRobot& robot, const Pose2& start, std::string& stopped,
                        const MarkersProgressFn& say) {
    RobotRuntime& rt = *robot.runtime;
    carry(robot, start);
    require(rt.startLearning("markers", "auto"), "learn.start (auto)");
    Json points = Json::array();
    // A day of robot time: far more than any building of the samples needs.
    const double limit = rt.time() + 86400.0;
    stopped = "no \"explored\" event within a day of robot time";
    while (rt.time() < limit) {
        rt.tick();
        bool done = false;
        for (const RuntimeEvent& event : rt.takeEvents())
            if (const auto* log = std::get_if<protocol::LogEvent>(&event); log && say) {
                say("  robot " + std::to_string(int(rt.time())) + " s: " + log->message);
            } else if (const auto* ev = std::get_if<protocol::LearnEvent>(&event)) {
                if (const auto point = protocol::learnedObservationPoint(*ev))
                    points.push_back(pointReport(*point));
                if (const auto explored = protocol::markersExplored(*ev)) {
                    stopped = explored->stopped.value_or("");
                    done = true;
                }
            }
        if (done)
            break;
    }
    return points;
}

// Calls step(a, b, t) for every step the robot truly walked since robot time `from`, from a to
// b arriving at t; a carry (SimBackend::place) is no step.
template <class Step> void forEachWalkedStep(const SimBackend& sim, double from, Step step) {
    const auto& trace = sim.trueTrace();
    for (size_t i = 1; i < trace.size(); ++i)
        if (trace[i].first >= from && !sim.carriedTo(i))
            step(trace[i - 1].second.t, trace[i].second.t, trace[i].first);
}

// Counts the times the robot's true path crossed a wall since robot time `from` (evaluation:
// the simulated humanoid walks through walls; a learning that does is wrong), and the first.
Json wallCrossings(const SimBackend& sim, double from) {
    std::vector<PlacementWall> walls;
    for (const auto& w : worldWalls(sim.world()))
        walls.push_back({w.a, w.b});
    int count = 0;
    Json first = nullptr;
    forEachWalkedStep(sim, from, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double t) {
        if ((a - b).norm() > 0 && crossesWall(walls, a, b) && count++ == 0)
            first = {{"x", a.x()}, {"y", a.y()}, {"t", t}};
    });
    return {{"count", count}, {"first_at", first}};
}

// Returns the length of the robot's true walk since time `from` (evaluation only): the path
// error of the estimates also counts their scatter, this is what the robot walked.
double trueWalk(const SimBackend& sim, double from) {
    double length = 0.0;
    forEachWalkedStep(sim, from, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double) {
        length += (b - a).norm();
    });
    return length;
}

struct TaskDrive {
    double duration_s = 0.0;
    std::string failure; // empty when the mission ended done
    MarkerNavResult nav;
};

// Uploads and runs one marker mission to `destination` in global map `mapId`, ticking the
// runtime until the mission ends or `limit_s` of robot time pass.
TaskDrive driveTask(RobotRuntime& rt, const std::string& name, int mapId,
                    const Eigen::Vector2d& destination, double limit_s) {
    MarkerMission mission;
    mission.name = name;
    mission.global_map = mapId;
    mission.destination = destination;
    const std::string text = markerMissionToJson(mission).dump();
    std::string id;
    require(rt.uploadMission(text, sha256Hex(text), id), "mission.upload");
    require(rt.startMission(id), "mission.start");
    TaskDrive out;
    const double t0 = rt.time();
    bool running = true;
    out.failure = "timeout: no arrival in " + std::to_string(static_cast<int>(limit_s)) + " s";
    while (running && rt.time() - t0 < limit_s) {
        rt.tick();
        for (const RuntimeEvent& event : rt.takeEvents())
            if (const auto* ev = std::get_if<protocol::MissionEvent>(&event);
                ev && ev->id == id && ev->state != protocol::MissionState::Running) {
                out.failure = ev->state == protocol::MissionState::Done ? "" : ev->reason;
                running = false;
            }
    }
    if (running)
        rt.abort();
    out.duration_s = rt.time() - t0;
    out.nav = rt.modality<MarkersModality>().navResult().value_or(MarkerNavResult{});
    return out;
}

// Best rigid 2-D alignment (Umeyama, no scale) of map points onto world points.
Pose2 rigidAlignment(const std::vector<Eigen::Vector2d>& from,
                     const std::vector<Eigen::Vector2d>& to) {
    Eigen::Matrix2Xd a(2, from.size()), b(2, to.size());
    for (size_t i = 0; i < from.size(); ++i)
        a.col(static_cast<Eigen::Index>(i)) = from[i], b.col(static_cast<Eigen::Index>(i)) = to[i];
    const Eigen::Matrix3d m = Eigen::umeyama(a, b, false);
    return Pose2(m.topRightCorner<2, 1>(), std::atan2(m(1, 0), m(0, 0)));
}

struct MapAlignment {
    Pose2 world_from_map;
    double mean_error_m = 0.0;
    int codes = 0;
    std::map<std::string, double> code_error_m; // label -> distance from its world position
};

// Aligns a global map to the world through its codes (evaluation: reads the world).
std::optional<MapAlignment> alignToWorld(const GlobalMap& map, const World& world) {
    std::vector<Eigen::Vector2d> from, to;
    std::vector<std::string> labels;
    for (const auto& [label, code] : map.codes)
        for (const auto& w : world.codes)
            if (w.label == label) {
                from.push_back(code.pose.t);
                to.emplace_back(w.x, w.y);
                labels.push_back(label);
            }
    if (from.empty())
        return std::nullopt;
    MapAlignment out;
    if (from.size() == 1) {
        // One code: its pose alone fixes the frame (position and face direction).
        const auto& code = map.codes.begin()->second;
        const auto& w = *std::find_if(world.codes.begin(), world.codes.end(),
                                      [&](const WorldCode& c) { return c.label == code.label; });
        out.world_from_map = Pose2(w.x, w.y, w.yaw) * code.pose.inverse();
    } else {
        out.world_from_map = rigidAlignment(from, to);
    }
    for (size_t i = 0; i < from.size(); ++i) {
        const double e = (out.world_from_map * from[i] - to[i]).norm();
        out.code_error_m[labels[i]] = e;
        out.mean_error_m += e / static_cast<double>(from.size());
    }
    out.codes = static_cast<int>(from.size());
    return out;
}

// The global map the robot navigates a task in: the one holding the observation point nearest
// the goal (an operator picks the destination on the map that covers it).
const GlobalMap* mapForGoal(const MarkerMap& map, const std::vector<MapAlignment>& align,
                            const Eigen::Vector2d& goal, size_t& index) {
    const GlobalMap* best = nullptr;
    double bestD = 1e18;
    for (size_t i = 0; i < map.global_maps.size(); ++i)
        for (const auto& [name, pose] : map.global_maps[i].observation_points) {
            const double d = (align[i].world_from_map * pose.t - goal).norm();
            if (d < bestD)
                bestD = d, best = &map.global_maps[i], index = i;
        }
    return best;
}

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v)
        s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

} // namespace

MarkersRunOutput runMarkersScenario(const Scenario& scenario, const MarkersProgressFn& progress) {
    if (!scenario.markers)
        throw std::invalid_argument("scenario \"" + scenario.name + "\" is not a markers scenario");
    const MarkersSpec& spec = *scenario.markers;
    auto say = [&](const std::string& s) {
        if (progress)
            progress(s);
    };
    MarkersRunOutput out;

    // --- Learning: the operator carries the robot to each observation point and sends
    // learn.mark, or the robot explores on its own.
    SimRobot learner = makeRobot(scenario, scenario.seed, 0);
    RobotRuntime& learning = *learner.runtime;
    const double learnStart = learning.time();
    Json rejected = Json::array();
    Json points = Json::array();
    std::int64_t images = 0;
    std::string stopped;
    if (spec.learn.automatic) {
        say("learning automatically");
        points = learnAutomatically(learner, spec.learn.start, stopped, progress);
    } else {
        require(learning.startLearning("markers"), "learn.start");
        for (const auto& point : spec.learn.observation_points) {
            say("learning at observation point " + point.name);
            const protocol::LearnMarkReply reply = learnPoint(learner, point, progress);
            for (const auto& r : reply.rejected)
                rejected.push_back(
                    {{"observation_point", point.name}, {"label", r.label}, {"reason", r.reason}});
            images += reply.images;
            points.push_back(pointReport(reply));
        }
    }
    const double learnDuration = learning.time() - learnStart;
    const Json crossings = wallCrossings(*learner.sim, learnStart);
    std::string mapId;
    // No point with a mapped code: the map stays empty and every task reports it.
    if (!learning.stopLearning(mapId))
        out.map = *learning.modality<MarkersModality>().map();
    std::vector<MapAlignment> align;
    std::set<std::string> mapped;
    double errorSum = 0;
    int errorCount = 0;
    Json codeErrors = Json::object();
    for (const auto& g : out.map.global_maps) {
        const auto a = alignToWorld(g, scenario.world);
        align.push_back(a.value_or(MapAlignment{}));
        for (const auto& [label, c] : g.codes)
            mapped.insert(label);
        if (a) {
            errorSum += a->mean_error_m * a->codes, errorCount += a->codes;
            for (const auto& [label, e] : a->code_error_m)
                codeErrors[label] = e;
        }
    }
    Json& report = out.report;
    report["scenario"] = scenario.name;
    report["modality"] = "markers";
    report["learning"] = {{"codes_in_world", scenario.world.codes.size()},
                          {"codes_mapped", mapped.size()},
                          {"mean_code_error_m", errorCount ? errorSum / errorCount : 0.0},
                          {"global_maps", out.map.global_maps.size()},
                          {"observation_points", out.map.local_maps.size()},
                          {"images", images},
                          {"duration_s", learnDuration},
                          {"code_errors_m", codeErrors},
                          {"rejected_codes", rejected},
                          {"mode", spec.learn.automatic ? "auto" : "supervised"},
                          {"points", points},
                          {"wall_crossings", crossings}};
    if (spec.learn.automatic && !stopped.empty())
        report["learning"]["stopped"] = stopped;

    // --- Tasks.
    Json tasks = Json::array();
    // The building as a robot walks it: each task's theoretical path goes through its doors.
    std::optional<PlacementSite> site;
    if (!spec.tasks.empty()) {
        try {
            site = placementSiteFor(scenario.world);
        } catch (const std::invalid_argument&) {
            // A world without nodes in free space: no walk to compare with.
        }
    }
    for (size_t ti = 0; ti < spec.tasks.size(); ++ti) {
        const MarkersTask& task = spec.tasks[ti];
        Json runs = Json::array();
        size_t gi = 0;
        const GlobalMap* map = mapForGoal(out.map, align, task.to, gi);
        const double straight = (task.to - task.from.t).norm();
        const std::optional<double> walk =
            site ? shortestWalk(*site, task.from.t, task.to) : std::nullopt;
        for (size_t wi = 0; wi < spec.robot.wear.size(); ++wi) {
            const MarkersWearSpec& w = spec.robot.wear[wi];
            for (int run = 1; run <= task.runs_per_robot; ++run) {
                say("task " + task.name + ", robot " + w.name + ", run " + std::to_string(run));
                const std::uint32_t seed =
                    scenario.seed * 7919u + static_cast<std::uint32_t>(ti * 1000 + wi * 100 + run);
                Json r{{"robot", w.name}, {"run", run}};
                if (!map) {
                    r["reached"] = false;
                    r["failure"] = "no global map";
                    runs.push_back(r);
                    continue;
                }
                SimRobot robot = makeRobot(scenario, seed, wi);
                robot.runtime->installMap<MarkersModality>(out.map);
                carry(robot, task.from);
                // The operator gives the destination on the map: the goal carried by the map's
                // alignment to the world (what clicking on the map next to its codes does).
                const Eigen::Vector2d goal = align[gi].world_from_map.inverse() * task.to;
                // Generous: ten times the straight walk plus an hour of sweeps.
                const double limit = 10.0 * straight / spec.robot.walk_speed + 3600.0;
                const double taskStart = robot.runtime->time();
                const TaskDrive drive = driveTask(*robot.runtime, task.name, map->id, goal, limit);
                const MarkerNavResult& res = drive.nav;
                const Pose2 truth = robot.sim->truePose();
                const double finalError = (truth.t - task.to).norm();
                // What reproduces the run on the daemon's runtime: the robot's seed and the
                // mission it was given.
                r["seed"] = seed;
                r["global_map"] = map->id;
                r["destination"] = {goal.x(), goal.y()};
                r["reached"] = finalError <= 0.3;
                // The daemon's own promise: a mission is done within the arrival tolerance.
                r["within_done_tolerance"] =
                    finalError <= runtimeConfigFor(scenario).markers_nav.arrival_tolerance_m;
                r["final_error_m"] = finalError;
                r["duration_s"] = drive.duration_s;
                r["path_error_pct"] =
                    straight > 0 ? 100.0 * (res.estimated_path_m - straight) / straight : 0.0;
                if (walk && *walk > 0)
                    r["detour_pct"] = 100.0 * (res.estimated_path_m - *walk) / *walk;
                r["pose_estimates"] = res.estimates.size();
                r["moves"] = res.moves;
                r["sweeps"] = res.sweeps;
                r["rechecks"] = res.rechecks;
                r["fused_confirmations"] = res.fused;
                const double walked = trueWalk(*robot.sim, taskStart);
                r["true_path_m"] = walked;
                if (walk && *walk > 0)
                    r["true_detour_pct"] = 100.0 * (walked - *walk) / *walk;
                r["navigator_arrived"] = res.reached;
                r["planned_over_free_floor"] = res.free_floor;
                r["estimated_drift"] = res.drift;
                const Json crossings = wallCrossings(*robot.sim, taskStart);
                r["wall_crossings"] = crossings["count"];
                if (crossings["count"].get<int>() > 0)
                    r["first_wall_crossing"] = crossings["first_at"];
                // The pose estimates carried into the world (evaluation), to read a detour.
                Json track = Json::array();
                for (const MarkerPoseEstimate& e : res.estimates) {
                    const Eigen::Vector2d p = align[gi].world_from_map * e.pose.t;
                    track.push_back(
                        {std::round(p.x() * 1000) / 1000, std::round(p.y() * 1000) / 1000});
                }
                r["estimates_world"] = track;
                if (!drive.failure.empty())
                    r["failure"] = drive.failure;
                runs.push_back(r);
            }
        }
        Json t{{"name", task.name}, {"straight_m", straight}};
        if (walk)
            t["shortest_walk_m"] = *walk;
        t["runs"] = runs;
        tasks.push_back(t);
    }
    report["tasks"] = tasks;
    return out;
}

std::string markersSummary(const nlohmann::ordered_json& report) {
    std::ostringstream s;
    char line[200];
    const auto& l = report["learning"];
    std::snprintf(line, sizeof line,
                  "learning: %d/%d codes mapped, mean code error %.3f m, %d global map(s), %d "
                  "observation points\n",
                  l["codes_mapped"].get<int>(), l["codes_in_world"].get<int>(),
                  l["mean_code_error_m"].get<double>(), l["global_maps"].get<int>(),
                  l["observation_points"].get<int>());
    s << line;
    for (const auto& t : report["tasks"]) {
        s << "task " << t["name"].get<std::string>() << "\n";
        s << "  robot      run  reached  duration (s)  path error (%)  final error (m)\n";
        std::vector<double> d, e;
        int reached = 0;
        for (const auto& r : t["runs"]) {
            const bool ok = r.value("reached", false);
            reached += ok;
            if (!r.contains("duration_s")) {
                s << "  " << r["robot"].get<std::string>() << "  (" << r.value("failure", "")
                  << ")\n";
                continue;
            }
            d.push_back(r["duration_s"].get<double>());
            e.push_back(r["path_error_pct"].get<double>());
            std::snprintf(line, sizeof line, "  %-10s %3d  %-7s  %12.2f  %14.2f  %15.3f\n",
                          r["robot"].get<std::string>().c_str(), r["run"].get<int>(),
                          ok ? "yes" : "no", d.back(), e.back(), r["final_error_m"].get<double>());
            s << line;
        }
        std::snprintf(line, sizeof line, "  %-10s      %d/%zu      %12.2f  %14.2f\n", "avg.",
                      reached, t["runs"].size(), mean(d), mean(e));
        s << line;
        // Path error is against the straight line (paper Table I); through rooms that runs
        // through walls, so the detour over the shortest walk through the doors says more.
        if (t.contains("shortest_walk_m") &&
            std::abs(t["shortest_walk_m"].get<double>() - t["straight_m"].get<double>()) > 0.01) {
            std::vector<double> detours;
            for (const auto& r : t["runs"])
                if (r.contains("detour_pct"))
                    detours.push_back(r["detour_pct"].get<double>());
            std::snprintf(line, sizeof line,
                          "  shortest walk through the doors %.2f m (straight %.2f m): mean "
                          "detour %.2f %%\n",
                          t["shortest_walk_m"].get<double>(), t["straight_m"].get<double>(),
                          mean(detours));
            s << line;
        }
    }
    return s.str();
}

} // namespace waymark
