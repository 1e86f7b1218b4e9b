#pragma once

// Test-only renderers: DataMatrix symbols (libdmtx's encoder) and chessboards seen through a
// camera of known pose, with their ground truth.

#include "sim/camera_model.hpp"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <string>

namespace waymark::testing {

// An encoded symbol: the bare symbol (no quiet zone), `module_px` pixels per module.
struct SymbolImage {
    cv::Mat pixels;         // 8-bit, black modules on white
    int rows = 0, cols = 0; // modules, finder pattern included
};

// Encodes `text` with libdmtx at symbol size `sizeIdx` (DmtxSymbol10x10, ... or
// DmtxSymbolSquareAuto). Throws std::runtime_error when the text does not fit.
SymbolImage encodeSymbol(const std::string& text, int sizeIdx, int module_px);

// A symbol pasted into a larger image, and where its corners went (DetectedCode order: L
// corner = bottom-left, bottom-right, top-right, top-left; pixel centres at integers).
struct RenderedCode {
    cv::Mat image;
    std::array<Eigen::Vector2d, 4> corners;
};

// Draws `symbol` with a white quiet zone of `quiet_modules` modules, mapped into a
// `size` grey image through `symbolToImage` (a homography from the symbol's pixel
// coordinates, origin at its top-left module's top-left corner, to image pixel coordinates).
// The background is a grey gradient; then Gaussian blur `blur_sigma` and noise `noise_sd`.
RenderedCode renderSymbol(const SymbolImage& symbol, const cv::Matx33d& symbolToImage,
                          cv::Size size, int quiet_modules, double blur_sigma, double noise_sd,
                          unsigned seed);

// Returns the homography from symbol pixel coordinates to image pixels for a code of side
// `size_m` at pose `camera_from_code` (code frame as CodePose: x right, y up, z out of the
// face) seen by an undistorted pinhole camera.
cv::Matx33d codeHomography(const SymbolImage& symbol, double size_m,
                           const Eigen::Isometry3d& camera_from_code,
                           const CameraIntrinsics& camera);

// Renders a chessboard of `cols` x `rows` inner corners and `square_m` squares (with a white
// border one square wide) at `camera_from_board` (board frame: origin at the first inner
// corner, x along a row, y down the columns, z into the board) through `camera`, distortion
// included. Returns an 8-bit grey image.
cv::Mat renderChessboard(int cols, int rows, double square_m,
                         const Eigen::Isometry3d& camera_from_board,
                         const CameraIntrinsics& camera);

} // namespace waymark::testing
