// Speed of loop closing (paper §4.1.2) on generated robot maps: one the size of the paper's
// largest (Tsukuba: about 15,000 trajectory points, 241 light records, 15 cycles of which 13
// dead ends, 1,253 m), and one of a million points. Only closeLoops(map,
// cyclesFromCrossings(map)) is timed. Never asserted in tests; run waymark-bench by hand.
#include "lights/loop_closing.hpp"
#include "lights/synthetic_maps.hpp"

#include <benchmark/benchmark.h>

namespace waymark {
namespace {

namespace syn = synthetic;

// A long corridor "spine" along x with, every `gap` metres, either a side dead end (out and
// back, alternately left and right) or a rectangular block driven round (its base re-driven
// along the spine), every junction light labelled as a crossing. `blockEvery`: one feature in
// that many is a block. The row spacing is chosen so the drive has about `rows` rows.
syn::Drive corridorNetwork(int features, int blockEvery, size_t rows, unsigned seed) {
    constexpr double gap = 21.5, deadEnd = 25.0, blockW = 30.0, blockH = 20.0;
    syn::Corridors c;
    c.spacing = 5.2;
    std::vector<std::string> walk{"S"};
    syn::DriveParams params;
    c.node("S", 0, 0);
    std::string last = "S";
    double x = 0, distance = 0;
    for (int k = 0; k < features; ++k) {
        const std::string j = "J" + std::to_string(k);
        x += gap;
        distance += gap;
        c.node(j, x, 0);
        c.edge(last, j);
        params.crossings.insert(j);
        const double side = k % 2 ? -1.0 : 1.0;
        if ((k + 1) % blockEvery == 0) {
            const std::string b = "K" + std::to_string(k), u = "U" + std::to_string(k),
                              v = "V" + std::to_string(k);
            c.node(b, x + blockW, 0), c.node(u, x + blockW, side * blockH),
                c.node(v, x, side * blockH);
            c.edge(j, b), c.edge(b, u), c.edge(u, v), c.edge(v, j);
            walk.insert(walk.end(), {j, b, u, v, j, b});
            x += blockW;
            last = b;
            distance += 3 * blockW + 2 * blockH;
        } else {
            const std::string t = "T" + std::to_string(k);
            c.node(t, x, side * deadEnd);
            c.edge(j, t);
            walk.insert(walk.end(), {j, t, j});
            last = j;
            distance += 2 * deadEnd;
        }
    }
    c.node("Z", x + gap, 0);
    c.edge(last, "Z");
    walk.push_back("Z");
    distance += gap;
    params.step = distance / static_cast<double>(rows - 1);
    params.bias = 0.0004;
    params.heading_noise = 0.001;
    params.distance_noise = 0.002;
    params.seed = seed;
    return syn::drive(c, walk, params);
}

const syn::Drive& tsukubaScale() {
    // 15 cycles: 13 dead ends and 2 blocks.
    static const syn::Drive d = corridorNetwork(15, 7, 15000, 7);
    return d;
}

const syn::Drive& millionRows() {
    // The same building, 66 times longer: about 1,000 cycles and 16,000 records.
    static const syn::Drive d = corridorNetwork(1000, 7, 1000000, 8);
    return d;
}

void closeLoopsOn(benchmark::State& state, const syn::Drive& d) {
    const UserMap check = closeLoops(d.map, cyclesFromCrossings(d.map));
    int deadEnds = 0;
    for (const auto& c : check.cycles)
        deadEnds += c.kind == CycleKind::DeadEnd;
    for (auto _ : state) {
        UserMap u = closeLoops(d.map, cyclesFromCrossings(d.map));
        benchmark::DoNotOptimize(u.trajectory.data());
    }
    state.counters["rows"] = static_cast<double>(d.map.trajectory.size());
    state.counters["records"] = static_cast<double>(d.map.lights.size());
    state.counters["cycles"] = static_cast<double>(check.cycles.size());
    state.counters["dead_ends"] = deadEnds;
    state.counters["user_lights"] = static_cast<double>(check.lights.size());
    state.counters["metres"] = d.distance;
}

void closeLoopsTsukubaScale(benchmark::State& state) {
    closeLoopsOn(state, tsukubaScale());
}
void closeLoopsMillion(benchmark::State& state) {
    closeLoopsOn(state, millionRows());
}

BENCHMARK(closeLoopsTsukubaScale)->Name("CloseLoops/TsukubaScale")->Unit(benchmark::kMillisecond);
BENCHMARK(closeLoopsMillion)->Name("CloseLoops/1M")->Unit(benchmark::kMillisecond);

} // namespace
} // namespace waymark
