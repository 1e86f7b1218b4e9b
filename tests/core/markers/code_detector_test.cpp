#include "code_render.hpp"
#include "marker_frames.hpp"
#include "markers/code_detector.hpp"

#include <dmtx.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <thread>

using namespace waymark;
using namespace waymark::testing;

namespace {

// A similarity (rotation, scale, translation) with a mild perspective tilt, from symbol pixels
// to image pixels, centred at `centre`.
cv::Matx33d placement(const SymbolImage& s, double angle, double scale, cv::Point2d centre,
                      double tiltX, double tiltY) {
    const double c = std::cos(angle) * scale, d = std::sin(angle) * scale;
    const cv::Matx33d toOrigin(1, 0, -0.5 * s.pixels.cols, 0, 1, -0.5 * s.pixels.rows, 0, 0, 1);
    const cv::Matx33d tilt(1, 0, 0, 0, 1, 0, tiltX, tiltY, 1);
    const cv::Matx33d rot(c, -d, centre.x, d, c, centre.y, 0, 0, 1);
    return rot * tilt * toOrigin;
}

double worstCornerError(const DetectedCode& code, const std::array<Eigen::Vector2d, 4>& truth) {
    double worst = 0;
    for (size_t i = 0; i < 4; ++i)
        worst = std::max(worst, (code.corners[i] - truth[i]).norm());
    return worst;
}

std::string readText(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// One test image of a directory of NAME.png beside NAME.txt (the exact text of its code).
struct LabelledImage {
    std::string name;
    cv::Mat gray;
    std::string expected;
};

// Returns every NAME.png of tests/data/markers/`sub` with its .txt; an image that does not
// load fails the calling test.
std::vector<LabelledImage> labelledImages(const std::string& sub) {
    std::vector<LabelledImage> out;
    const std::filesystem::path dir =
        std::filesystem::path(WAYMARK_TEST_DATA_DIR) / "markers" / sub;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".png")
            continue;
        std::filesystem::path txt = entry.path();
        txt.replace_extension(".txt");
        out.push_back({entry.path().filename().string(),
                       cv::imread(entry.path().string(), cv::IMREAD_GRAYSCALE), readText(txt)});
        EXPECT_FALSE(out.back().gray.empty()) << entry.path();
    }
    return out;
}

} // namespace

// Corners come back in libdmtx's fitted order (L corner first), each within 2 px, for 10x10
// symbols at any rotation, several scales, tilt, blur and noise.
TEST(CodeDetector, Reads10x10SymbolsWithCornersInOrder) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> angle(-CV_PI, CV_PI), scale(0.6, 1.6), tilt(-4e-4, 4e-4),
        pos(-60, 60);
    const SymbolImage sym = encodeSymbol("A01", DmtxSymbol10x10, 6);
    ASSERT_EQ(sym.rows, 10);
    double worst = 0;
    for (int i = 0; i < 40; ++i) {
        const cv::Matx33d h = placement(sym, angle(rng), scale(rng),
                                        {320 + pos(rng), 240 + pos(rng)}, tilt(rng), tilt(rng));
        const RenderedCode r = renderSymbol(sym, h, {640, 480}, 2, 0.8, 4.0, unsigned(i));
        const CodeDetectionResult res = detectCodes(r.image);
        ASSERT_EQ(res.codes.size(), 1u) << "render " << i;
        EXPECT_EQ(res.codes[0].label, "A01");
        const double err = worstCornerError(res.codes[0], r.corners);
        EXPECT_LT(err, 2.0) << "render " << i;
        worst = std::max(worst, err);
    }
    RecordProperty("worst_corner_error_px", std::to_string(worst));
}

// Larger and rectangular symbols read the same way (the brief: any symbol size).
TEST(CodeDetector, ReadsOtherSymbolSizes) {
    struct Case {
        int size;
        const char* text;
        int module;
    };
    const Case cases[] = {{DmtxSymbol12x12, "B17", 5},
                          {DmtxSymbol16x16, "corridor-7", 5},
                          {DmtxSymbol24x24, "Waymark observation point 12", 4},
                          {DmtxSymbol32x32, "The quick brown fox jumps over the lazy dog 0123", 4},
                          {DmtxSymbol8x18, "R2D2", 5},
                          {DmtxSymbol16x36, "rectangular symbol", 4}};
    int i = 0;
    for (const Case& c : cases) {
        const SymbolImage sym = encodeSymbol(c.text, c.size, c.module);
        const cv::Matx33d h = placement(sym, 0.4 + 0.9 * i, 1.0, {330, 250}, 2e-4, -1e-4);
        const RenderedCode r = renderSymbol(sym, h, {640, 480}, 2, 0.7, 3.0, unsigned(100 + i));
        const CodeDetectionResult res = detectCodes(r.image);
        ASSERT_EQ(res.codes.size(), 1u) << c.text;
        EXPECT_EQ(res.codes[0].label, c.text);
        EXPECT_LT(worstCornerError(res.codes[0], r.corners), 2.0) << c.text;
        ++i;
    }
}

// The candidate regions alone (no whole-image pass) find small codes in a robot-sized frame,
// and several codes of one frame are all read.
TEST(CodeDetector, CandidatesFindSeveralCodesInALargeFrame) {
    const SymbolImage a = encodeSymbol("A01", DmtxSymbol10x10, 4);
    const SymbolImage b = encodeSymbol("A02", DmtxSymbol10x10, 4);
    RenderedCode ra =
        renderSymbol(a, placement(a, 0.3, 1.0, {300, 400}, 0, 0), {1280, 960}, 2, 0.8, 3.0, 1);
    // Paste the second code into the first frame: render it on its own and copy its square.
    const RenderedCode rb =
        renderSymbol(b, placement(b, -0.8, 1.2, {900, 600}, 3e-4, 0), {1280, 960}, 2, 0.8, 3.0, 2);
    const cv::Rect second(820, 520, 160, 160);
    rb.image(second).copyTo(ra.image(second));
    CodeDetectorParams params;
    params.whole_image_fallback = false;
    const CodeDetectionResult res = detectCodes(ra.image, params);
    ASSERT_EQ(res.codes.size(), 2u);
    std::set<std::string> labels;
    for (const auto& c : res.codes) {
        labels.insert(c.label);
        const auto& truth = c.label == "A01" ? ra.corners : rb.corners;
        EXPECT_LT(worstCornerError(c, truth), 2.0) << c.label;
        EXPECT_GT(c.score, 0.0);
    }
    EXPECT_EQ(labels, (std::set<std::string>{"A01", "A02"}));
    EXPECT_GE(res.candidates_tried, 2);
    EXPECT_GT(res.ms, 0.0);
}

// A frame with edges, boxes, discs and text but no code yields no code.
TEST(CodeDetector, NoCodeInAClutteredFrameWithoutOne) {
    cv::Mat img(480, 640, CV_8UC1, cv::Scalar(150));
    cv::rectangle(img, {50, 50, 120, 110}, cv::Scalar(30), cv::FILLED);
    cv::rectangle(img, {250, 60, 90, 90}, cv::Scalar(20), 4);
    cv::circle(img, {480, 120}, 50, cv::Scalar(40), cv::FILLED);
    cv::putText(img, "EXIT 12", {60, 330}, cv::FONT_HERSHEY_SIMPLEX, 2.0, cv::Scalar(10), 5);
    for (int x = 0; x < 640; x += 12)
        cv::line(img, {x, 400}, {x, 470}, cv::Scalar(x % 24 ? 20 : 230), 5);
    cv::Mat noise(img.size(), CV_8UC1);
    cv::randn(noise, 0, 5);
    img += noise;
    const CodeDetectionResult res = detectCodes(img);
    EXPECT_TRUE(res.codes.empty());
    EXPECT_GE(res.candidates_tried, 1);
    // An empty or uniform image is not an error either.
    EXPECT_TRUE(detectCodes(cv::Mat()).codes.empty());
    EXPECT_TRUE(detectCodes(cv::Mat(100, 100, CV_8UC1, cv::Scalar(128))).codes.empty());
}

// The candidate scores favour the code over distractors: it comes first.
TEST(CodeDetector, CodeRegionScoresAboveDistractors) {
    const SymbolImage sym = encodeSymbol("A05", DmtxSymbol10x10, 5);
    RenderedCode r =
        renderSymbol(sym, placement(sym, 0.2, 1.0, {450, 300}, 0, 0), {640, 480}, 2, 0.8, 3.0, 9);
    cv::rectangle(r.image, {40, 40, 150, 40}, cv::Scalar(20), cv::FILLED); // elongated
    cv::rectangle(r.image, {60, 200, 80, 80}, cv::Scalar(40), 2);          // hollow square
    const auto candidates = findCodeCandidates(r.image);
    ASSERT_FALSE(candidates.empty());
    const cv::Rect& best = candidates[0].box;
    EXPECT_TRUE(best.contains({450, 300})) << best;
}

// Real photographs and scans (zxing-cpp samples, tests/data/markers/photos): the decoded text
// equals the .txt beside each image.
TEST(CodeDetector, ReadsPhotographs) {
    int tested = 0;
    for (const auto& image : labelledImages("photos")) {
        ASSERT_FALSE(image.gray.empty()) << image.name;
        const CodeDetectionResult res = detectCodes(image.gray);
        ASSERT_EQ(res.codes.size(), 1u) << image.name;
        EXPECT_EQ(res.codes[0].label, image.expected) << image.name;
        ++tested;
    }
    EXPECT_GE(tested, 5);
}

namespace {

// Every code of every image as text: label, corners to 1e-9 px and size; one line per code.
std::string fingerprint(const std::vector<cv::Mat>& images, const CodeDetectorParams& params) {
    std::ostringstream out;
    out.precision(12);
    for (size_t i = 0; i < images.size(); ++i) {
        const CodeDetectionResult r = detectCodes(images[i], params);
        out << "image " << i << ": " << r.candidates_tried << " candidates, " << r.regions_tried
            << " regions\n";
        for (const auto& c : r.codes) {
            out << "  " << c.label << " " << c.rows << "x" << c.cols;
            for (const auto& p : c.corners)
                out << " " << p.x() << "," << p.y();
            out << "\n";
        }
    }
    return out.str();
}

} // namespace

TEST(CodeDetector, SameImagesSameCodesUnderLoad) {
    // Limits count regions, not milliseconds: the photographs (whole-image passes included)
    // and the robot's settings give identical codes, corners and work counts whether the
    // machine is idle or every core is busy. With wall-clock budgets a loaded machine read
    // fewer codes.
    // The robot's settings also run on the whole zxing set and on the rendered head-camera
    // frames the benchmark reads: what the robot itself sees.
    std::vector<cv::Mat> images, robotImages;
    for (const auto& image : labelledImages("photos"))
        images.push_back(image.gray);
    std::sort(images.begin(), images.end(),
              [](const cv::Mat& a, const cv::Mat& b) { return a.total() < b.total(); });
    ASSERT_GE(images.size(), 5u);
    robotImages = images;
    for (const auto& image : labelledImages("zxing-datamatrix-3"))
        robotImages.push_back(image.gray);
    for (const auto& f : bench::markerBenchFrames())
        robotImages.push_back(f.image);
    ASSERT_GE(robotImages.size(), images.size() + 27 + 20);
    const CodeDetectorParams photos, robot = CodeDetectorParams::forRobotFrames();
    const std::string idle = fingerprint(images, photos),
                      idleRobot = fingerprint(robotImages, robot);

    std::atomic<bool> stop{false};
    std::vector<std::thread> load;
    const unsigned cores = std::max(2u, std::thread::hardware_concurrency());
    for (unsigned k = 0; k < 2 * cores; ++k)
        load.emplace_back([&stop] {
            volatile double x = 1.0;
            while (!stop.load(std::memory_order_relaxed))
                for (int i = 0; i < 100000; ++i)
                    x = x * 1.0000001 + 1e-9;
        });
    const std::string busy = fingerprint(images, photos),
                      busyRobot = fingerprint(robotImages, robot);
    stop = true;
    for (auto& t : load)
        t.join();
    EXPECT_EQ(idle, busy);
    EXPECT_EQ(idleRobot, busyRobot);
    EXPECT_NE(idle.find("  "), std::string::npos) << "no code read at all:\n" << idle;
}

TEST(CodeDetector, NoWrongLabelOnTheWholeZxingSet) {
    // A wrong label puts the robot somewhere else: every read must be the .txt's text. Reads
    // that a second sampling does not confirm are dropped (CodeDetectionResult::unconfirmed).
    // 19 of the 27 read when this test was written, 20 since strongly slanted symbols are
    // rectified (zxing-cpp 1.4 reads 18 of them; libdmtx alone on the whole image fewer); the
    // count must not fall. The six 2x2-region symbols printed on curved labels read in neither.
    int images = 0, read = 0;
    for (const auto& image : labelledImages("zxing-datamatrix-3")) {
        ++images;
        ASSERT_FALSE(image.gray.empty()) << image.name;
        const CodeDetectionResult res = detectCodes(image.gray);
        for (const auto& c : res.codes)
            EXPECT_EQ(c.label, image.expected) << image.name << ": a wrong label";
        read += !res.codes.empty() ? 1 : 0;
        // The robot's own settings (no whole-image pass) may read fewer, never another label.
        for (const auto& c : detectCodes(image.gray, CodeDetectorParams::forRobotFrames()).codes)
            EXPECT_EQ(c.label, image.expected) << image.name << ": a wrong label, robot settings";
    }
    EXPECT_EQ(images, 27);
    EXPECT_GE(read, 20);
}

TEST(CodeDetector, SymbolsOfOnePixelModulesReadRightOrNotAtAll) {
    // A photographed symbol of 1-pixel modules read "c++" as "l+" and a control byte: at that
    // size a module's ink spreads into its neighbours and libdmtx decodes a plausible wrong
    // grid. Drawn at 1 to 2.5 px per module, slanted, blurred and noisy, such a symbol must
    // read as its own text or not at all (below about 2 px per module none reads).
    const SymbolImage sym = encodeSymbol("c++", DmtxSymbol10x10, 1);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> scale(1.0, 2.5), angle(-0.6, 0.6), blur(0.3, 0.8),
        tilt(-1e-3, 1e-3), pos(-40, 40);
    int wrong = 0, read = 0;
    for (int i = 0; i < 12; ++i) {
        const cv::Matx33d h = placement(sym, angle(rng), scale(rng),
                                        {160 + pos(rng), 120 + pos(rng)}, tilt(rng), tilt(rng));
        const RenderedCode r = renderSymbol(sym, h, {320, 240}, 2, blur(rng), 3.0, unsigned(i));
        for (const CodeDetectorParams& params :
             {CodeDetectorParams{}, CodeDetectorParams::forRobotFrames()})
            for (const auto& c : detectCodes(r.image, params).codes) {
                ++read;
                if (c.label != "c++") {
                    ++wrong;
                    ADD_FAILURE() << "render " << i << ": read \"" << c.label << "\"";
                }
            }
    }
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(read, 0) << "no render read at all: the test would prove nothing";
    RecordProperty("reads", std::to_string(read));
}

TEST(CodeDetector, ASymbolInStrongPerspectiveReadsOnceRectified) {
    // zxing's dm-2: a phone lying on a table shows its code as a trapezoid, inside the screen's
    // outline. The code is found only as a blob inside another blob's hole, and libdmtx's
    // parallelogram fit finds no region in it until the blob is warped square.
    LabelledImage phone;
    for (auto& image : labelledImages("zxing-datamatrix-3"))
        if (image.name == "dm-2.png")
            phone = image;
    ASSERT_FALSE(phone.gray.empty());
    const CodeDetectionResult r = detectCodes(phone.gray);
    ASSERT_EQ(r.codes.size(), 1u);
    EXPECT_EQ(r.codes[0].label, phone.expected);
    CodeDetectorParams plain;
    plain.rectify_tries = 0;
    EXPECT_TRUE(detectCodes(phone.gray, plain).codes.empty());
    // The corners map back through the warp onto the symbol: the read is confirmed on them.
    EXPECT_EQ(r.unconfirmed, 0);
    for (const auto& c : r.codes[0].corners)
        EXPECT_TRUE(c.x() > 70 && c.x() < 195 && c.y() > 30 && c.y() < 100) << c.transpose();
}

TEST(CodeDetector, NoFalseReadOnTheBenchmarkFrames) {
    // The detection benchmark's 20 rendered head-camera frames with the robot's settings: a
    // label not drawn in a frame is a false read (1 before reads were confirmed: "E07" in a
    // frame of A06 and others). 26 of the 32 codes wholly in view read.
    bench::DecodeTally tally;
    for (const auto& f : bench::markerBenchFrames()) {
        std::vector<std::string> labels;
        for (const auto& c : detectCodes(f.image, CodeDetectorParams::forRobotFrames()).codes)
            labels.push_back(c.label);
        tally.add(f, labels);
    }
    EXPECT_EQ(tally.false_reads, 0);
    EXPECT_EQ(tally.truth, 32);
    EXPECT_GE(tally.read, 26);
}
