// The markers modality's per-frame reading (issue 6, Benchmarks): our DetectCodes against
// libdmtx and zxing-cpp on the whole frame, all on the same 20 rendered 1280x960 head camera
// frames. Each iteration reads every frame; counters give ms per frame and the decode rate
// (codes read / codes wholly in view). Never asserted in tests; run waymark-bench by hand:
//   waymark-bench --benchmark_filter='DetectCodes|WholeFrame|RenderHeadView'
#include "marker_frames.hpp"
#include "markers/code_detector.hpp"

#include <benchmark/benchmark.h>
#include <dmtx.h>
#define ZX_USE_UTF8 // Result::text() as UTF-8 std::string
#include <ZXing/ReadBarcode.h>

#include <chrono>
#include <functional>
#include <memory>

namespace waymark::bench {
namespace {

using Reader = std::function<std::vector<std::string>(const cv::Mat&)>;

void runReader(benchmark::State& state, const Reader& read) {
    const auto& frames = markerBenchFrames();
    DecodeTally tally;
    for (const auto& f : frames)
        tally.add(f, read(f.image)); // the decode rate, from one untimed pass
    double seconds = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        for (const auto& f : frames) {
            auto labels = read(f.image);
            benchmark::DoNotOptimize(labels);
        }
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    const double n = double(state.iterations()) * double(frames.size());
    state.SetItemsProcessed(int64_t(n));
    state.counters["ms_per_frame"] = 1e3 * seconds / n;
    state.counters["decode_rate"] = tally.rate();
    state.counters["codes_truth"] = tally.truth;
    state.counters["codes_read"] = tally.read;
    state.counters["false_reads"] = tally.false_reads;
}

// The robot's settings: candidates only, work-bounded (CodeDetectorParams::forRobotFrames).
std::vector<std::string> ourReader(const cv::Mat& image) {
    static const CodeDetectorParams params = CodeDetectorParams::forRobotFrames();
    std::vector<std::string> out;
    for (const auto& c : detectCodes(image, params).codes)
        out.push_back(c.label);
    return out;
}

// libdmtx as a plain program would use it: the whole frame, every region, no time limit.
std::vector<std::string> dmtxReader(const cv::Mat& image) {
    std::vector<std::string> out;
    cv::Mat pixels = image.isContinuous() ? image : image.clone();
    DmtxImage* img = dmtxImageCreate(pixels.data, pixels.cols, pixels.rows, DmtxPack8bppK);
    DmtxDecode* dec = dmtxDecodeCreate(img, 1);
    while (DmtxRegion* reg = dmtxRegionFindNext(dec, nullptr)) {
        if (DmtxMessage* msg = dmtxDecodeMatrixRegion(dec, reg, DmtxUndefined)) {
            out.emplace_back(reinterpret_cast<const char*>(msg->output),
                             size_t(std::max(0, msg->outputIdx)));
            dmtxMessageDestroy(&msg);
        }
        dmtxRegionDestroy(&reg);
    }
    dmtxDecodeDestroy(&dec);
    dmtxImageDestroy(&img);
    return out;
}

// zxing-cpp with its defaults (try harder, rotations), DataMatrix only, all symbols.
std::vector<std::string> zxingReader(const cv::Mat& image) {
    ZXing::DecodeHints hints;
    hints.setFormats(ZXing::BarcodeFormat::DataMatrix);
    const ZXing::ImageView view(image.data, image.cols, image.rows, ZXing::ImageFormat::Lum,
                                int(image.step));
    std::vector<std::string> out;
    for (const auto& r : ZXing::ReadBarcodes(view, hints))
        if (r.isValid())
            out.push_back(r.text());
    return out;
}

void DetectCodes(benchmark::State& state) {
    runReader(state, ourReader);
}

void DmtxWholeFrame(benchmark::State& state) {
    runReader(state, dmtxReader);
}

void ZxingWholeFrame(benchmark::State& state) {
    runReader(state, zxingReader);
}

// The simulator's cost per frame (target: under 30 ms), cycling through the bench poses.
void RenderHeadView(benchmark::State& state) {
    const World world = markerBenchWorld();
    const auto poses = markerBenchPoses(world);
    HeadCameraRenderer renderer(world);
    size_t i = 0;
    for (auto _ : state) {
        const auto& [body, yaw] = poses[i % poses.size()];
        const HeadView& v = renderer.render(body, yaw, {}, std::uint32_t(i));
        benchmark::DoNotOptimize(v.image.data);
        ++i;
    }
    state.SetItemsProcessed(state.iterations());
}

} // namespace

BENCHMARK(DetectCodes)->Unit(benchmark::kMillisecond);
BENCHMARK(DmtxWholeFrame)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(ZxingWholeFrame)->Unit(benchmark::kMillisecond);
BENCHMARK(RenderHeadView)->Unit(benchmark::kMillisecond);

} // namespace waymark::bench
