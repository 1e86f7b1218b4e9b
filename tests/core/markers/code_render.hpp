#pragma once

// Test helpers over the simulator's symbol drawing (core/sim/code_render.hpp): a symbol pasted
// into a plain image with its ground truth, for detector and pose tests that need no world.

#include "camera/camera_model.hpp"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <random>
#include <string>

namespace waymark::testing {

// An encoded symbol: the bare symbol (no quiet zone), `module_px` pixels per module.
struct SymbolImage {
    cv::Mat pixels;         // 8-bit, black modules on white
    int rows = 0, cols = 0; // modules, finder pattern included
};

// Encodes `text` at libdmtx symbol size `sizeIdx` (DmtxSymbol10x10, ... or
// DmtxSymbolSquareAuto) with the project's encoder (core/markers/code_encoder). Rectangular
// sizes, which that encoder does not offer, go to libdmtx directly. Throws when the text does
// not fit.
SymbolImage encodeSymbol(const std::string& text, int sizeIdx, int module_px);

// A symbol pasted into a larger image, and where its corners went (DetectedCode order: L
// corner = bottom-left, bottom-right, top-right, top-left; pixel centres at integers).
struct RenderedCode {
    cv::Mat image;
    std::array<Eigen::Vector2d, 4> corners;
};

// Draws `symbol` with a white quiet zone of `quiet_modules` modules, mapped into a `size` grey
// image through `symbolToImage` (a pixel-edge homography, as core/sim/code_render.hpp). The
// background is a grey gradient; then Gaussian blur `blur_sigma` and noise `noise_sd`.
RenderedCode renderSymbol(const SymbolImage& symbol, const cv::Matx33d& symbolToImage,
                          cv::Size size, int quiet_modules, double blur_sigma, double noise_sd,
                          unsigned seed);

// Returns the homography from symbol pixels to image pixels for a code of side `size_m` at
// pose `camera_from_code` seen by an undistorted pinhole camera (waymark::codeHomography).
cv::Matx33d codeHomography(const SymbolImage& symbol, double size_m,
                           const Eigen::Isometry3d& camera_from_code,
                           const CameraIntrinsics& camera);

// Returns a random pose of a chessboard of `cols` x `rows` inner corners and `square_m` squares
// seen by a camera (renderChessboard's board frame): tilted by up to 0.5 rad about x and y,
// spun by up to 0.3 rad, its centre `distance` metres ahead (uniform in [near, far]) and off
// the optical axis by up to `offset` metres.
Eigen::Isometry3d randomBoardPose(std::mt19937& rng, int cols, int rows, double square_m,
                                  double near, double far, double offset);

} // namespace waymark::testing
