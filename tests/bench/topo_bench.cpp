// Speed of the topo modality's work (paper §III-IV; the paper's point is that it is cheap):
// one full 640x480 depth frame to corridor features, and one belief step on a large map.
// Never asserted in tests.
#include "sim/corridor_topology.hpp"
#include "sim/depth_camera.hpp"
#include "topo/corridor_features.hpp"
#include "topo/topo_belief.hpp"

#include <benchmark/benchmark.h>

#include <random>

namespace waymark {
namespace {

// A crossroad 4 m ahead in 2.4 m corridors.
World crossroad() {
    World w;
    w.name = "bench";
    for (const auto& [n, p] : std::vector<std::pair<std::string, Eigen::Vector2d>>{
             {"S", {-6, 0}}, {"X", {4, 0}}, {"E", {14, 0}}, {"N", {4, 10}}, {"W", {4, -10}}}) {
        w.nodes[n] = p;
        w.node_order.push_back(n);
    }
    w.edges = {{"S", "X"}, {"X", "E"}, {"X", "N"}, {"X", "W"}};
    return w;
}

void depthCurveClassify(benchmark::State& state) {
    const auto walls = worldWalls(crossroad());
    DepthCameraSpec spec; // 640 x 480, 57 x 43 degrees, Kinect-like noise and gaps
    std::mt19937 rng(5);
    const DepthFrame frame = renderDepth(walls, 2.6, Pose2(0, 0, 0), spec, 0, spec.height, rng);
    for (auto _ : state) {
        const CorridorObservation o = observeCorridor(frame);
        benchmark::DoNotOptimize(o.features);
    }
}
BENCHMARK(depthCurveClassify)->Name("DepthCurveClassify")->Unit(benchmark::kMicrosecond);

// A square grid of crossroads with about `branches` branches (every state a hypothesis).
TopoMap gridMap(int branches) {
    World w;
    w.name = "grid";
    const int n = int(std::ceil(std::sqrt(branches / 2.0))) + 1;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const std::string id = std::to_string(i) + "_" + std::to_string(j);
            w.nodes[id] = Eigen::Vector2d(10.0 * i, 7.0 * j + 0.5 * i);
            w.node_order.push_back(id);
            if (i > 0)
                w.edges.push_back({std::to_string(i - 1) + "_" + std::to_string(j), id});
            if (j > 0)
                w.edges.push_back({std::to_string(i) + "_" + std::to_string(j - 1), id});
        }
    return corridorTopology(w).asMap();
}

void topoBeliefUpdate(benchmark::State& state) {
    const TopoMap map = gridMap(int(state.range(0)));
    const std::vector<TopoState> states = map.states();
    TopoBelief belief;
    for (auto _ : state) {
        state.PauseTiming();
        belief.reset(states); // every state still possible: the most work a step can be
        state.ResumeTiming();
        belief.act(map, TurnAction::Forward);
        belief.observe(map, 7, 10.0);
        benchmark::DoNotOptimize(belief.beliefs());
    }
    state.counters["branches"] = double(map.branchCount());
}
BENCHMARK(topoBeliefUpdate)->Name("TopoBeliefUpdate")->Arg(1000)->Unit(benchmark::kMicrosecond);

} // namespace
} // namespace waymark
