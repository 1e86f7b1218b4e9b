// Speed of the lights modality's per-frame work: rendering a ceiling image in simulation and
// finding the light in it (paper §3). Never asserted in tests; run waymark-bench by hand.
#include "lights/light_detector.hpp"
#include "sim/ceiling_camera.hpp"
#include "sim/world.hpp"

#include <benchmark/benchmark.h>

namespace waymark {
namespace {

// A ceiling 2.6 m up with one tube slightly off the camera axis, or with none.
World benchWorld(bool withLight) {
    World world;
    world.name = withLight ? "one-light" : "empty-ceiling";
    world.ceiling.height = 2.6;
    if (withLight)
        world.lights.push_back({"L1", 0.3, 0.1, 0.2, 1.2, 0.15});
    return world;
}

// The 640x480 frame the default camera sees from the origin.
cv::Mat renderFrame(CeilingCamera& camera, const World& world) {
    return camera.render(world, Pose2(0.0, 0.0, 0.0));
}

void detectIn(benchmark::State& state, bool withLight) {
    CeilingCamera camera(CeilingCameraSpec{}, 7);
    const World world = benchWorld(withLight);
    const cv::Mat frame = renderFrame(camera, world);
    const CameraIntrinsics& intrinsics = camera.spec().intrinsics;
    const DetectionResult check = detectLight(frame, intrinsics);
    if ((check.outcome == DetectionOutcome::Found) != withLight) {
        state.SkipWithError(withLight ? "the light was not found" : "a light was found");
        return;
    }
    for (auto _ : state) {
        DetectionResult result = detectLight(frame, intrinsics);
        benchmark::DoNotOptimize(result);
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(toString(check.outcome));
}

void lightDetection(benchmark::State& state) {
    detectIn(state, true);
}

void lightDetectionNoLight(benchmark::State& state) {
    detectIn(state, false);
}

void ceilingCameraRender(benchmark::State& state) {
    CeilingCamera camera(CeilingCameraSpec{}, 7);
    const World world = benchWorld(true);
    for (auto _ : state) {
        cv::Mat frame = renderFrame(camera, world);
        benchmark::DoNotOptimize(frame.data);
    }
    state.SetItemsProcessed(state.iterations());
}

BENCHMARK(lightDetection)->Name("LightDetection")->Unit(benchmark::kMicrosecond);
BENCHMARK(lightDetectionNoLight)->Name("LightDetection/NoLight")->Unit(benchmark::kMicrosecond);
BENCHMARK(ceilingCameraRender)->Name("CeilingCameraRender")->Unit(benchmark::kMicrosecond);

} // namespace
} // namespace waymark
