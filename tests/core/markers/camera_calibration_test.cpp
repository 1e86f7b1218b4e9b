#include "base/input_error.hpp"
#include "camera/camera_calibration.hpp"
#include "code_render.hpp"
#include "sim/chessboard_render.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <random>

using namespace waymark;

namespace {

CameraIntrinsics trueCamera() {
    CameraIntrinsics c;
    c.width = 1280;
    c.height = 960;
    c.fx = 1085.0;
    c.fy = 1078.0;
    c.cx = 652.0;
    c.cy = 471.0;
    c.k1 = -0.12;
    c.k2 = 0.03;
    c.p1 = c.p2 = c.k3 = 0;
    return c;
}

// Board views spread over the image at various tilts, as a person waving a board would give.
std::vector<cv::Mat> boardViews(const CameraIntrinsics& cam, const ChessboardSpec& board, int n) {
    std::mt19937 rng(11);
    std::vector<cv::Mat> views;
    while (int(views.size()) < n) {
        const Eigen::Isometry3d t = waymark::testing::randomBoardPose(
            rng, board.cols, board.rows, board.square_m, 0.45, 0.8, 0.09);
        views.push_back(renderChessboard(board.cols, board.rows, board.square_m, t, cam));
    }
    return views;
}

} // namespace

// Calibration from rendered views recovers the simulator's fx, fy, cx, cy within 1%.
TEST(CameraCalibration, RecoversRenderedIntrinsics) {
    const CameraIntrinsics truth = trueCamera();
    const ChessboardSpec board{9, 6, 0.025};
    std::vector<std::vector<cv::Point2f>> corners;
    for (const cv::Mat& view : boardViews(truth, board, 12))
        if (auto c = findChessboard(view, board))
            corners.push_back(*c);
    ASSERT_GE(corners.size(), 10u);
    const CalibrationResult r = calibrateFromViews(corners, {truth.width, truth.height}, board);
    EXPECT_NEAR(r.camera.fx, truth.fx, 0.01 * truth.fx);
    EXPECT_NEAR(r.camera.fy, truth.fy, 0.01 * truth.fy);
    EXPECT_NEAR(r.camera.cx, truth.cx, 0.01 * truth.cx);
    EXPECT_NEAR(r.camera.cy, truth.cy, 0.01 * truth.cy);
    EXPECT_NEAR(r.camera.k1, truth.k1, 0.03);
    EXPECT_LT(r.rms_px, 0.5);

    // The YAML round-trips through OpenCV FileStorage with the field names tools expect.
    const std::string yaml = cameraYaml(r);
    EXPECT_NE(yaml.find("camera_matrix: !!opencv-matrix"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("distortion_coefficients: !!opencv-matrix"), std::string::npos);
    EXPECT_NE(yaml.find("image_width: 1280"), std::string::npos);
    const auto path = std::filesystem::temp_directory_path() / "waymark_camera_test.yaml";
    { std::ofstream(path) << yaml; }
    const CameraIntrinsics back = readCameraYaml(path.string());
    std::filesystem::remove(path);
    EXPECT_DOUBLE_EQ(back.fx, r.camera.fx);
    EXPECT_DOUBLE_EQ(back.cy, r.camera.cy);
    EXPECT_DOUBLE_EQ(back.k1, r.camera.k1);
    EXPECT_EQ(back.width, 1280);
    EXPECT_EQ(back.height, 960);
}

// No board, no corners; too few views is refused.
TEST(CameraCalibration, RefusesMissingBoardsAndTooFewViews) {
    const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(128));
    EXPECT_FALSE(findChessboard(blank, {}).has_value());
    EXPECT_THROW(calibrateFromViews({}, {640, 480}, {}), std::invalid_argument);
}

// Bad calibration files are refused with the field named, before OpenCV allocates anything
// (found by tests/fuzz/camera_yaml: a corrupt "rows" asked OpenCV for 48 GB).
TEST(CameraCalibration, BadYamlNamesTheField) {
    const std::string head = "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n";
    const std::string dist = "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n"
                             "   dt: d\n   data: [ -0.2, 0.05, 0., 0., 0. ]\n";
    const auto matrix = [](const std::string& rows, const std::string& data) {
        return "camera_matrix: !!opencv-matrix\n   rows: " + rows + "\n   cols: 3\n   dt: d\n" +
               "   data: [ " + data + " ]\n";
    };
    const std::string good = "400., 0., 319.5, 0., 400., 239.5, 0., 0., 1.";
    const auto message = [](const std::string& text) -> std::string {
        try {
            parseCameraYaml(text, "cam.yaml");
        } catch (const InputError& e) {
            return e.what();
        }
        return "accepted";
    };
    EXPECT_DOUBLE_EQ(parseCameraYaml(head + matrix("3", good) + dist, "cam.yaml").fx, 400.0);
    EXPECT_EQ(message(head + matrix("100000000", good) + dist),
              "cam.yaml: camera_matrix: expected at most 9 elements, as many in data as rows x "
              "cols");
    EXPECT_EQ(message(head + matrix("3", ".nan, 0., 319.5, 0., 400., 239.5, 0., 0., 1.") + dist),
              "cam.yaml: camera_matrix: expected finite numbers");
    EXPECT_EQ(message(head + matrix("3", "-4., 0., 319.5, 0., 400., 239.5, 0., 0., 1.") + dist),
              "cam.yaml: camera_matrix: expected positive focal lengths fx and fy");
    EXPECT_EQ(message(""), "cam.yaml: not a camera calibration: line 1 is not a %YAML:1.x header");
    // OpenCV 4.6 loops for ever on this one (found by tests/fuzz/camera_yaml).
    EXPECT_EQ(message("%YAML:1.0\n---%YAML:0\n1.---\nimage_width: 128\n"),
              "cam.yaml: not a camera calibration: line 2 is not of a calibration file");
    EXPECT_EQ(message("%YAML:1.0\n---\n" + matrix("3", good) + dist),
              "cam.yaml: image_width: expected integer image_width and image_height");
    // A 30 kB comment overflowed std::regex's recursion (found by tests/fuzz/camera_yaml); a
    // line of 2048 characters is still read.
    const std::string longest = "#" + std::string(2047, 'x') + "\n";
    EXPECT_DOUBLE_EQ(parseCameraYaml(head + longest + matrix("3", good) + dist, "cam.yaml").fx,
                     400.0);
    EXPECT_EQ(message(head + "#" + std::string(30000, 'x') + "\n" + matrix("3", good) + dist),
              "cam.yaml: not a camera calibration: line 5 is longer than 2048 characters");
}
