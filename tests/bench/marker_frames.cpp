#include "marker_frames.hpp"

#include <algorithm>
#include <cmath>

namespace waymark::bench {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kHalfWidth = 1.5;
} // namespace

World markerBenchWorld() {
    World w;
    w.name = "marker-bench";
    w.corridor_width = 2 * kHalfWidth;
    w.nodes = {{"A", {0.0, 0.0}}, {"B", {10.0, 0.0}}};
    w.node_order = {"A", "B"};
    w.edges = {{"A", "B"}};
    const double xs[] = {1.0, 1.35, 1.7, 3.5, 5.0, 6.5, 6.85, 8.3};
    int i = 0;
    for (double x : xs)
        w.codes.push_back({"A0" + std::to_string(++i), x, kHalfWidth, 0.55, -0.5 * kPi, 0.08});
    return w;
}

std::vector<std::pair<Pose2, double>> markerBenchPoses(const World& world) {
    // (code index, distance, angle off the face normal, head offset, body heading)
    struct View {
        int code;
        double d, a, head, body;
    };
    const View views[] = {
        {3, 0.5, 0.0, 0.0, 0.0},   {4, 0.7, 0.3, 0.1, 0.3},    {5, 0.9, -0.5, -0.1, 0.0},
        {7, 1.1, 0.7, 0.05, 1.0},  {3, 1.3, -0.78, 0.0, -0.2}, {4, 1.5, 0.2, -0.15, 0.5},
        {7, 1.7, 0.0, 0.1, 1.5},   {3, 1.9, 0.4, 0.0, 0.0},    {4, 2.1, -0.3, 0.05, 0.0},
        {7, 2.3, 0.1, -0.05, 1.2}, {3, 2.5, 0.0, 0.0, 0.8},    {4, 2.5, 0.5, 0.0, 0.0},
        {1, 1.2, 0.0, 0.0, 1.0},   {1, 1.6, 0.3, 0.0, 0.0},    {5, 1.4, -0.2, 0.05, 0.7},
        {5, 2.0, 0.4, -0.1, 0.0},  {1, 0.9, -0.4, 0.0, 0.0},
    };
    std::vector<std::pair<Pose2, double>> out;
    for (const View& v : views) {
        const WorldCode& c = world.codes[size_t(v.code)];
        const Eigen::Vector2d n(std::cos(c.yaw), std::sin(c.yaw)), side(-n.y(), n.x());
        const Eigen::Vector2d cam =
            Eigen::Vector2d(c.x, c.y) + v.d * (std::cos(v.a) * n + std::sin(v.a) * side);
        const Eigen::Vector2d to = Eigen::Vector2d(c.x, c.y) - cam;
        out.emplace_back(Pose2(cam, v.body),
                         wrapAngle(std::atan2(to.y(), to.x()) - v.body + v.head));
    }
    // No code in view: facing the bare right wall, and down the corridor's empty end.
    out.emplace_back(Pose2(2.5, 0.5, -0.5 * kPi), 0.0);
    out.emplace_back(Pose2(7.5, 0.8, -1.2), -0.3);
    out.emplace_back(Pose2(4.0, 0.0, kPi), 0.0);
    return out;
}

const std::vector<MarkerFrame>& markerBenchFrames() {
    static const std::vector<MarkerFrame> frames = [] {
        const World world = markerBenchWorld();
        HeadCameraRenderer renderer(world);
        std::vector<MarkerFrame> out;
        std::uint32_t seed = 1;
        for (const auto& [body, yaw] : markerBenchPoses(world)) {
            const HeadView& v = renderer.render(body, yaw, {}, seed++);
            MarkerFrame f;
            f.image = v.image.clone();
            for (const auto& c : v.codes) {
                f.drawn.insert(c.label);
                if (c.complete) {
                    f.complete.insert(c.label);
                    f.distance_m[c.label] = c.distance_m;
                    // The camera in the code's frame, against the face normal (code z).
                    const Eigen::Vector3d cam = c.camera_from_code.inverse().translation();
                    f.angle_rad[c.label] = std::acos(std::clamp(cam.normalized().z(), -1.0, 1.0));
                    if (f.nearest_m == 0.0 || c.distance_m < f.nearest_m)
                        f.nearest_m = c.distance_m;
                }
            }
            out.push_back(std::move(f));
        }
        return out;
    }();
    return frames;
}

void DecodeTally::add(const MarkerFrame& frame, const std::vector<std::string>& labels) {
    truth += int(frame.complete.size());
    std::set<std::string> seen;
    for (const auto& l : labels) {
        if (!seen.insert(l).second)
            continue;
        if (frame.complete.count(l))
            ++read;
        else if (!frame.drawn.count(l))
            ++false_reads;
    }
}

} // namespace waymark::bench
