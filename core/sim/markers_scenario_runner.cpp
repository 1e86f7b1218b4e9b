#include "sim/markers_scenario_runner.hpp"

#include "markers/code_detector.hpp"
#include "markers/code_pose.hpp"
#include "markers/head_geometry.hpp"
#include "markers/local_map.hpp"
#include "markers/marker_localization.hpp"
#include "markers/marker_map_edit.hpp"
#include "markers/marker_navigation.hpp"
#include "markers/observation_sweep.hpp"
#include "sim/head_camera.hpp"
#include "sim/step_model.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace waymark {

namespace {

using Json = nlohmann::ordered_json;

HeadCameraSpec cameraSpec(const MarkersCameraSpec& c) {
    HeadCameraSpec s;
    s.width = c.width, s.height = c.height;
    s.hfov_deg = c.hfov_deg, s.vfov_deg = c.vfov_deg;
    s.height_m = c.height_m;
    return s;
}

// The robot's view of the world: rendered frames and the detector; time on the robot clock.
class MarkerEyes {
  public:
    MarkerEyes(const World& world, const MarkersRobotSpec& robot, std::uint32_t seed)
        : renderer_(world, cameraSpec(robot.camera), seed), robot_(robot),
          camera_(renderer_.spec().intrinsics()) {}

    // Returns the codes decoded in one frame from `truth` with the head at `yaw`.
    std::vector<DetectedCode> look(const Pose2& truth, double yaw) {
        const HeadView& view = renderer_.render(truth, yaw, {}, ++frame_);
        clock_s += robot_.image_ms / 1000.0 + std::abs(yaw - headYaw_) / kHeadSpeed;
        headYaw_ = yaw;
        ++images;
        return detectCodes(view.image, robot_.code_detector).codes;
    }

    // Returns the codes of one frame as planar poses in the body frame.
    std::vector<CodeInBody> codesInBody(const Pose2& truth, double yaw) {
        std::vector<CodeInBody> out;
        for (const DetectedCode& c : look(truth, yaw))
            if (const auto pose = estimateCodePose(c.corners, robot_.code_size, camera_))
                out.push_back({c.label, planarCodeInBody(pose->camera_from_code, yaw,
                                                         robot_.camera.height_m)});
        return out;
    }

    const CameraIntrinsics& camera() const { return camera_; }
    double clock_s = 0.0;
    int images = 0;

  private:
    static constexpr double kHeadSpeed = 2.0; // rad/s, the head's panning speed
    HeadCameraRenderer renderer_;
    MarkersRobotSpec robot_;
    CameraIntrinsics camera_;
    std::uint32_t frame_ = 0;
    double headYaw_ = 0.0;
};

// Learns one observation point with the shared sweep (markers/observation_sweep.hpp).
LocalMapBuild learnPoint(MarkerEyes& eyes, const ObservationPointSpec& point,
                         const MarkersSpec& spec, const std::vector<double>& sweep) {
    ObservationSweep s(point.name, sweep, spec.learn.images_per_code, spec.robot.code_size,
                       eyes.camera(), spec.robot.camera.height_m);
    while (const auto yaw = s.nextYaw())
        s.addImage(eyes.look(point.pose, *yaw));
    return s.finish();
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
};

// Aligns a global map to the world through its codes (evaluation: reads the world).
std::optional<MapAlignment> alignToWorld(const GlobalMap& map, const World& world) {
    std::vector<Eigen::Vector2d> from, to;
    for (const auto& [label, code] : map.codes)
        for (const auto& w : world.codes)
            if (w.label == label) {
                from.push_back(code.pose.t);
                to.emplace_back(w.x, w.y);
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
    for (size_t i = 0; i < from.size(); ++i)
        out.mean_error_m +=
            (out.world_from_map * from[i] - to[i]).norm() / static_cast<double>(from.size());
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
    MarkerNavParams nav;
    nav.move_length = spec.robot.move_length;
    nav.head_yaw_limit = spec.robot.head_yaw_limit;
    const std::vector<double> sweep = sweepYaws(nav);

    // --- Learning.
    MarkerEyes learner(scenario.world, spec.robot, scenario.seed);
    Json rejected = Json::array();
    for (const auto& point : spec.learn.observation_points) {
        say("learning at observation point " + point.name);
        LocalMapBuild build = learnPoint(learner, point, spec, sweep);
        for (const auto& r : build.rejected)
            rejected.push_back(
                {{"observation_point", point.name}, {"label", r.label}, {"reason", r.reason}});
        addLocalMap(out.map, std::move(build.map));
    }
    std::vector<MapAlignment> align;
    std::set<std::string> mapped;
    double errorSum = 0;
    int errorCount = 0;
    for (const auto& g : out.map.global_maps) {
        const auto a = alignToWorld(g, scenario.world);
        align.push_back(a.value_or(MapAlignment{}));
        for (const auto& [label, c] : g.codes)
            mapped.insert(label);
        if (a)
            errorSum += a->mean_error_m * a->codes, errorCount += a->codes;
    }
    Json& report = out.report;
    report["scenario"] = scenario.name;
    report["modality"] = "markers";
    report["learning"] = {{"codes_in_world", scenario.world.codes.size()},
                          {"codes_mapped", mapped.size()},
                          {"mean_code_error_m", errorCount ? errorSum / errorCount : 0.0},
                          {"global_maps", out.map.global_maps.size()},
                          {"observation_points", spec.learn.observation_points.size()},
                          {"images", learner.images},
                          {"duration_s", learner.clock_s},
                          {"rejected_codes", rejected}};

    // --- Tasks.
    Json tasks = Json::array();
    for (size_t ti = 0; ti < spec.tasks.size(); ++ti) {
        const MarkersTask& task = spec.tasks[ti];
        Json runs = Json::array();
        size_t gi = 0;
        const GlobalMap* map = mapForGoal(out.map, align, task.to, gi);
        const double straight = (task.to - task.from.t).norm();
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
                StepModel walker({w.heading_bias, w.heading_sd, w.distance_scale, w.distance_sd},
                                 {spec.robot.walk_speed, spec.robot.turn_speed}, seed);
                MarkerEyes eyes(scenario.world, spec.robot, seed);
                Pose2 truth = task.from, odometry = task.from;
                double walkTime = 0.0;
                // The operator gives the destination on the map: the goal carried by the map's
                // alignment to the world (what clicking on the map next to its codes does).
                const Eigen::Vector2d goal = align[gi].world_from_map.inverse() * task.to;
                const MarkerNavResult res = navigateMarkers(
                    *map, std::nullopt, goal, nav,
                    [&](double yaw) { return eyes.codesInBody(truth, yaw); },
                    [&](double turn, double distance) {
                        const MoveResult m = walker.move(truth, odometry, {turn, distance});
                        truth = m.truth, odometry = m.odometry, walkTime += m.duration_s;
                    },
                    [&] { return eyes.clock_s + walkTime; });
                const double finalError = (truth.t - task.to).norm();
                r["reached"] = finalError <= 0.3;
                r["final_error_m"] = finalError;
                r["duration_s"] = eyes.clock_s + walkTime;
                r["path_error_pct"] =
                    straight > 0 ? 100.0 * (res.estimated_path_m - straight) / straight : 0.0;
                r["pose_estimates"] = res.estimates.size();
                r["moves"] = res.moves;
                r["sweeps"] = res.sweeps;
                r["navigator_arrived"] = res.reached;
                if (!res.failure.empty())
                    r["failure"] = res.failure;
                runs.push_back(r);
            }
        }
        tasks.push_back({{"name", task.name}, {"straight_m", straight}, {"runs", runs}});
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
    }
    return s.str();
}

} // namespace waymark
