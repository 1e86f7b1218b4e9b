// Speed of the topo modality's per-frame work: one full 640x480 depth frame to corridor
// features (paper §III; the paper's point is that this is cheap). Never asserted in tests.
#include "topo/corridor_features.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <cmath>
#include <random>

namespace waymark {
namespace {

struct Wall {
    Eigen::Vector2d a, b;
};

// A crossroad (Y7) 3 m ahead of a 2 m wide corridor, as floor segments of vertical walls.
std::vector<Wall> crossroad() {
    const double w = 1.0, x0 = 3.0, x1 = 5.0, far = 12.0;
    return {{{-10, w}, {x0, w}},      {{-10, -w}, {x0, -w}},      {{x0, w}, {x0, w + far}},
            {{x1, w}, {x1, w + far}}, {{x0, -w}, {x0, -w - far}}, {{x1, -w}, {x1, -w - far}},
            {{x1, w}, {x1 + far, w}}, {{x1, -w}, {x1 + far, -w}}, {{x1 + far, -w}, {x1 + far, w}}};
}

// The whole frame a 57° depth camera at the origin sees, with Kinect-like noise and dropouts;
// every row sees the same walls (floor and ceiling are left out: only the band matters).
DepthFrame renderFrame() {
    DepthFrame f;
    f.camera.width = 640;
    f.camera.height = 480;
    f.camera.cx = 319.5;
    f.camera.cy = 239.5;
    f.camera.fx = f.camera.fy = 320.0 / std::tan(28.5 * 3.14159265358979 / 180.0);
    f.camera.k1 = f.camera.k2 = f.camera.p1 = f.camera.p2 = f.camera.k3 = 0.0;
    f.depth = cv::Mat1f(480, 640, 0.0f);
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    const std::vector<Wall> walls = crossroad();
    for (int u = 0; u < 640; ++u) {
        const Eigen::Vector2d dir(1.0, -(u - f.camera.cx) / f.camera.fx); // world: x ahead, y left
        double best = 1e9;
        for (const Wall& w : walls) {
            const Eigen::Vector2d e = w.b - w.a;
            const double den = dir.x() * e.y() - dir.y() * e.x();
            if (std::abs(den) < 1e-12)
                continue;
            const double t = (w.a.x() * e.y() - w.a.y() * e.x()) / den;
            const double s = (w.a.x() * dir.y() - w.a.y() * dir.x()) / den;
            if (t > 0.0 && s >= 0.0 && s <= 1.0)
                best = std::min(best, t);
        }
        for (int r = 0; r < 480; ++r)
            if (best <= 8.0 && uni(rng) > 0.02)
                f.depth(r, u) = static_cast<float>(best + 0.0015 * best * best * noise(rng));
    }
    return f;
}

void depthCurveClassify(benchmark::State& state) {
    const DepthFrame frame = renderFrame();
    const CorridorObservation check = observeCorridor(frame);
    if (check.features != FeatureVector{1, 1, 1}) {
        state.SkipWithError("the crossroad was not recognised");
        return;
    }
    for (auto _ : state) {
        CorridorObservation o = observeCorridor(frame);
        benchmark::DoNotOptimize(o);
    }
    state.SetItemsProcessed(state.iterations());
}

BENCHMARK(depthCurveClassify)->Name("DepthCurveClassify")->Unit(benchmark::kMicrosecond);

} // namespace
} // namespace waymark
