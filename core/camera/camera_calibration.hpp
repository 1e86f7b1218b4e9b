#pragma once

#include "camera/camera_model.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// A printed chessboard: inner-corner counts (OpenCV's pattern size) and the square side.
struct ChessboardSpec {
    int cols = 9, rows = 6;  // inner corners per row and per column
    double square_m = 0.025; // side of one square, metres
};

struct CalibrationResult {
    CameraIntrinsics camera; // width/height, fx, fy, cx, cy, k1, k2, p1, p2, k3
    double rms_px = 0.0;     // RMS reprojection error over every corner of every view
    int views = 0;           // views that took part
};

// Returns the board's inner corners in an 8-bit grey image, refined to sub-pixel accuracy
// (findChessboardCorners then cornerSubPix), or nothing when the whole board is not found.
std::optional<std::vector<cv::Point2f>> findChessboard(const cv::Mat& gray,
                                                       const ChessboardSpec& board);

// Calibrates a camera (calibrateCamera, 5 distortion coefficients) from the corners of at
// least 3 views of `board` in images of `imageSize`. Throws std::invalid_argument when fewer
// views are given.
CalibrationResult calibrateFromViews(const std::vector<std::vector<cv::Point2f>>& views,
                                     cv::Size imageSize, const ChessboardSpec& board);

// Returns the calibration as OpenCV FileStorage YAML, the layout OpenCV's calibration sample
// and ROS camera tools read: image_width, image_height, camera_matrix (3x3 opencv-matrix),
// distortion_coefficients (1x5), plus avg_reprojection_error and views.
std::string cameraYaml(const CalibrationResult& result);

// Reads a camera YAML written by cameraYaml (or OpenCV's calibration sample: the same
// layout). Throws InputError naming `path` when a field is missing or malformed, or when a
// line is not of that layout (OpenCV's own parser hangs on some malformed text).
CameraIntrinsics readCameraYaml(const std::string& path);

// Same as readCameraYaml for YAML text already in memory; `source` names it in messages.
CameraIntrinsics parseCameraYaml(const std::string& text, const std::string& source);

} // namespace waymark
