#include "camera/camera_calibration.hpp"
#include "code_render.hpp"
#include "markers/code_detector.hpp"
#include "markers/code_pose.hpp"
#include "sim/chessboard_render.hpp"
#include "sim/corridor_walls.hpp"
#include "sim/head_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>

using namespace waymark;

namespace {

// A straight corridor along x of the given width, from x = 0 to x = length.
World corridor(double width, double length) {
    World w;
    w.name = "test-corridor";
    w.corridor_width = width;
    w.nodes = {{"A", {0.0, 0.0}}, {"B", {length, 0.0}}};
    w.node_order = {"A", "B"};
    w.edges = {{"A", "B"}};
    return w;
}

// A code on the left wall (y = +width/2), facing into the corridor.
WorldCode leftWallCode(const std::string& label, double x, double width) {
    return {label, x, 0.5 * width, 0.55, -0.5 * kPi, 0.08};
}

// The body pose that puts the camera `distance` metres (horizontally) from the code `c`, seen
// `angle` radians off its face normal, and the head yaw that centres the code.
std::pair<Pose2, double> viewOf(const WorldCode& c, double distance, double angle,
                                double bodyTheta = 0.0) {
    const Eigen::Vector2d n(std::cos(c.yaw), std::sin(c.yaw));
    const Eigen::Vector2d side(-n.y(), n.x());
    const Eigen::Vector2d cam =
        Eigen::Vector2d(c.x, c.y) + distance * (std::cos(angle) * n + std::sin(angle) * side);
    const Eigen::Vector2d toCode = Eigen::Vector2d(c.x, c.y) - cam;
    const double yaw = wrapAngle(std::atan2(toCode.y(), toCode.x()) - bodyTheta);
    return {Pose2(cam, bodyTheta), yaw};
}

double worstCornerError(const DetectedCode& d, const CodeInView& t) {
    double worst = 0;
    for (size_t i = 0; i < 4; ++i)
        worst = std::max(worst, (d.corners[i] - t.corners[i]).norm());
    return worst;
}

const DetectedCode* findLabel(const CodeDetectionResult& r, const std::string& label) {
    for (const auto& c : r.codes)
        if (c.label == label)
            return &c;
    return nullptr;
}

} // namespace

// The intrinsics follow the paper's field of view; the principal point is the image centre.
TEST(HeadCamera, IntrinsicsFromFieldOfView) {
    const CameraIntrinsics c = HeadCameraSpec{}.intrinsics();
    EXPECT_EQ(c.width, 1280);
    EXPECT_EQ(c.height, 960);
    EXPECT_NEAR(2 * std::atan(0.5 * 1280 / c.fx) * 180 / kPi, 60.9, 1e-9);
    EXPECT_NEAR(2 * std::atan(0.5 * 960 / c.fy) * 180 / kPi, 47.6, 1e-9);
    EXPECT_DOUBLE_EQ(c.cx, 639.5);
    EXPECT_DOUBLE_EQ(c.cy, 479.5);
}

// Corridor walls: two side walls and two end walls for one straight corridor; an L-shaped
// pair of corridors gets a closed outer corner and an open inner one.
TEST(HeadCamera, CorridorWallsFollowTheGraph) {
    const World straight = corridor(2.0, 6.0);
    const auto walls = corridorWalls(straight);
    ASSERT_EQ(walls.size(), 4u);
    double total = 0;
    for (const auto& w : walls)
        total += (w.b - w.a).norm();
    EXPECT_NEAR(total, 2 * 8.0 + 2 * 2.0, 1e-9);

    World ell = straight;
    ell.nodes["C"] = {6.0, 5.0};
    ell.node_order.push_back("C");
    ell.edges.push_back({"B", "C"});
    double ellTotal = 0;
    for (const auto& w : corridorWalls(ell))
        ellTotal += (w.b - w.a).norm();
    // Outer boundary of the L: 8 + 7 (outer sides), 6 + 5 (inner sides), 2 + 2 (end walls).
    EXPECT_NEAR(ellTotal, 8.0 + 7.0 + 6.0 + 5.0 + 2.0 + 2.0, 1e-6);
}

// Rendered head frames of known pose: every complete code is read, its corners in
// DetectedCode order within 1.5 px of the truth, and nothing else is read.
TEST(HeadCamera, DetectionAndCornerOrderOnRenderedFrames) {
    World w = corridor(2.2, 8.0);
    for (int i = 0; i < 7; ++i)
        w.codes.push_back(leftWallCode("A0" + std::to_string(i + 1), 1.0 + i, 2.2));
    HeadCameraRenderer renderer(w);
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> dist(0.6, 1.6), angle(-0.6, 0.6), theta(-0.5, 0.5),
        offset(-0.12, 0.12);
    int complete = 0, read = 0;
    double worst = 0;
    for (int f = 0; f < 16; ++f) {
        const WorldCode& target = w.codes[size_t(f % 7)];
        auto [body, yaw] = viewOf(target, dist(rng), angle(rng), theta(rng));
        const HeadView& view = renderer.render(body, yaw + offset(rng), {}, std::uint32_t(f));
        const CodeDetectionResult det = detectCodes(view.image);
        std::set<std::string> truthLabels;
        for (const auto& t : view.codes) {
            truthLabels.insert(t.label);
            if (!t.complete || t.distance_m > 1.8)
                continue;
            ++complete;
            const DetectedCode* d = findLabel(det, t.label);
            EXPECT_NE(d, nullptr) << "frame " << f << " code " << t.label << " at " << t.distance_m
                                  << " m";
            if (!d)
                continue;
            ++read;
            const double err = worstCornerError(*d, t);
            EXPECT_LT(err, 1.5) << "frame " << f << " code " << t.label;
            worst = std::max(worst, err);
        }
        for (const auto& d : det.codes)
            EXPECT_TRUE(truthLabels.count(d.label)) << "frame " << f << " read " << d.label;
    }
    EXPECT_GE(complete, 16);
    RecordProperty("codes_read", read);
    RecordProperty("worst_corner_error_px", std::to_string(worst));
}

// A wall between the camera and a code hides it; half a wall hides it partly (drawn, not
// complete); with no wall it is complete.
TEST(HeadCamera, WallsHideCodes) {
    World w = corridor(2.2, 6.0);
    w.codes.push_back(leftWallCode("A01", 3.0, 2.2));
    const Pose2 body(3.0, -0.5, 0.5 * kPi); // facing the code's wall
    {
        const HeadView v = renderHeadView(w, body, 0.0);
        ASSERT_EQ(v.codes.size(), 1u);
        EXPECT_TRUE(v.codes[0].complete);
        EXPECT_NEAR(v.codes[0].distance_m, std::hypot(1.6, 0.1), 1e-9);
        EXPECT_EQ(detectCodes(v.image).codes.size(), 1u);
    }
    {
        World blocked = w;
        blocked.walls.push_back({{2.5, 0.3}, {3.5, 0.3}});
        const HeadView v = renderHeadView(blocked, body, 0.0);
        EXPECT_TRUE(v.codes.empty());
        EXPECT_TRUE(detectCodes(v.image).codes.empty());
    }
    {
        World half = w;
        half.walls.push_back({{2.0, 0.3}, {3.0, 0.3}}); // ends at the code's centre line
        const HeadView v = renderHeadView(half, body, 0.0);
        ASSERT_EQ(v.codes.size(), 1u);
        EXPECT_FALSE(v.codes[0].complete);
    }
}

// A code whose printed face looks away, or that is behind the camera or outside its field of
// view, is not drawn.
TEST(HeadCamera, OnlyCodesFacingTheCameraInViewAreDrawn) {
    World w = corridor(2.2, 6.0);
    WorldCode away = leftWallCode("A01", 3.0, 2.2);
    away.yaw = 0.5 * kPi; // faces into the wall
    w.codes.push_back(away);
    const Pose2 body(3.0, -0.5, 0.5 * kPi);
    EXPECT_TRUE(renderHeadView(w, body, 0.0).codes.empty());

    World facing = corridor(2.2, 6.0);
    facing.codes.push_back(leftWallCode("A01", 3.0, 2.2));
    EXPECT_TRUE(renderHeadView(facing, Pose2(3.0, -0.5, -0.5 * kPi), 0.0).codes.empty()); // behind
    EXPECT_TRUE(renderHeadView(facing, body, 1.2).codes.empty());  // head turned away
    EXPECT_EQ(renderHeadView(facing, body, 0.3).codes.size(), 1u); // still in the 60.9 deg view
}

// Renders are reproducible: the same seed gives the same image; another seed changes the noise.
TEST(HeadCamera, SeededRendersAreReproducible) {
    World w = corridor(2.2, 6.0);
    w.codes.push_back(leftWallCode("A01", 3.0, 2.2));
    HeadCameraRenderer r(w);
    const Pose2 body(2.0, -0.3, 0.4);
    const cv::Mat a = r.render(body, 0.3, {}, 5).image.clone();
    const cv::Mat b = r.render(body, 0.3, {}, 5).image.clone();
    const cv::Mat c = r.render(body, 0.3, {}, 6).image.clone();
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
    EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
}

// Pose error against ground truth by distance and viewing angle (paper §III-A: accurate to
// 1.5 m, usable to 2.5 m and pi/4). Position error is the worst over seeds and head offsets.
TEST(HeadCamera, PoseErrorByDistanceAndAngle) {
    World w = corridor(7.0, 10.0); // walls far enough to stand 2.5 m from a code
    w.codes.push_back(leftWallCode("A01", 5.0, 7.0));
    HeadCameraRenderer renderer(w);
    const CameraIntrinsics cam = renderer.spec().intrinsics();
    const double distances[] = {0.5, 1.0, 1.5, 2.0, 2.5};
    const double angles[] = {0.0, kPi / 8, kPi / 4};
    std::printf("pose error (worst of 6 views), position cm / angle deg\n");
    std::printf("distance  0 rad          pi/8          pi/4\n");
    for (double d : distances) {
        std::printf("%4.1f m ", d);
        for (double a : angles) {
            double worstM = 0, worstDeg = 0;
            int seen = 0;
            for (int k = 0; k < 6; ++k) {
                auto [body, yaw] = viewOf(w.codes[0], d, (k % 2 ? -a : a), 0.2 * (k - 3));
                const double headOffset = 0.12 * ((k % 3) - 1); // code left, centre, right
                const HeadView& v =
                    renderer.render(body, yaw + headOffset, {}, std::uint32_t(100 * d + k));
                ASSERT_EQ(v.codes.size(), 1u);
                const CodeDetectionResult det = detectCodes(v.image);
                const DetectedCode* dc = findLabel(det, "A01");
                if (!dc) {
                    // Reading is asserted where the paper says detection works.
                    EXPECT_GT(d, 2.0) << d << " m, " << a << " rad, view " << k;
                    continue;
                }
                ++seen;
                const auto pose = estimateCodePose(dc->corners, 0.08, cam);
                ASSERT_TRUE(pose.has_value());
                const Eigen::Isometry3d& truth = v.codes[0].camera_from_code;
                const double errM =
                    (pose->camera_from_code.translation() - truth.translation()).norm();
                const double errDeg =
                    Eigen::AngleAxisd(pose->camera_from_code.linear().transpose() * truth.linear())
                        .angle() *
                    180 / kPi;
                worstM = std::max(worstM, errM);
                worstDeg = std::max(worstDeg, errDeg);
                // As code_pose_test claims: within 1 cm to 1.5 m (measured 0.7 cm), 3 cm
                // beyond (2.2 cm). Orientation too: a frontal view is the worst (the planar
                // pose's tilt ambiguity; measured 3.2 deg to 1.5 m, 10.5 deg at 2.5 m).
                EXPECT_LT(errM, d <= 1.5 ? 0.01 : 0.03) << d << " m, " << a << " rad";
                EXPECT_LT(errDeg, d <= 1.5 ? 4.0 : 12.0) << d << " m, " << a << " rad";
            }
            EXPECT_GE(seen, d <= 2.0 ? 6 : 4) << d << " m, " << a << " rad";
            std::printf("  %5.2f / %5.2f", 100 * worstM, worstDeg);
            RecordProperty("err_cm_d" + std::to_string(int(d * 10)) + "_a" +
                               std::to_string(int(std::lround(a * 8 / kPi))),
                           std::to_string(100 * worstM));
        }
        std::printf("\n");
    }
}

// Calibration from chessboards rendered with the head camera's intrinsics recovers them
// within 1% (the simulator renders pinhole, so the distortion found is near zero).
TEST(HeadCamera, CalibrationRecoversTheSimulatorsIntrinsics) {
    const CameraIntrinsics truth = HeadCameraSpec{}.intrinsics();
    const ChessboardSpec board{9, 6, 0.03};
    std::mt19937 rng(4);
    std::vector<std::vector<cv::Point2f>> views;
    for (int i = 0; i < 12; ++i) {
        const Eigen::Isometry3d t = waymark::testing::randomBoardPose(
            rng, board.cols, board.rows, board.square_m, 0.5, 0.9, 0.12);
        const cv::Mat img = renderChessboard(board.cols, board.rows, board.square_m, t, truth);
        if (auto c = findChessboard(img, board))
            views.push_back(*c);
    }
    ASSERT_GE(views.size(), 10u);
    const CalibrationResult r = calibrateFromViews(views, {truth.width, truth.height}, board);
    EXPECT_NEAR(r.camera.fx, truth.fx, 0.01 * truth.fx);
    EXPECT_NEAR(r.camera.fy, truth.fy, 0.01 * truth.fy);
    EXPECT_NEAR(r.camera.cx, truth.cx, 0.01 * truth.cx);
    EXPECT_NEAR(r.camera.cy, truth.cy, 0.01 * truth.cy);
    EXPECT_NEAR(r.camera.k1, 0.0, 0.03);
}
