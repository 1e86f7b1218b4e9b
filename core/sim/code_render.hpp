#pragma once

// Drawing DataMatrix symbols through a pinhole camera, shared by the head camera simulator and
// the tests. Homographies here work in pixel-edge coordinates: pixel (i, j) covers [i, i+1) x
// [j, j+1), so a symbol of W x H pixels spans [0, W] x [0, H].

#include "camera/camera_model.hpp"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace waymark {

// Returns the homography from the pixel-edge coordinates of a bare symbol image of
// `symbol_px` (no quiet zone) to image pixel-edge coordinates, for a code of side `size_m` at
// `camera_from_code` (code frame as CodePose: x right, y up, z out of the face) seen by the
// undistorted pinhole part of `camera`.
cv::Matx33d codeHomography(cv::Size symbol_px, double size_m,
                           const Eigen::Isometry3d& camera_from_code,
                           const CameraIntrinsics& camera);

// Returns where the symbol's corners land (pixel centres at integers, DetectedCode order: L
// corner = bottom-left, bottom-right, top-right, top-left) for a symbol of `symbol_px` drawn
// through `symbol_to_image`.
std::array<Eigen::Vector2d, 4> symbolCorners(cv::Size symbol_px,
                                             const cv::Matx33d& symbol_to_image);

// Paints a bare symbol image (8-bit, 0 = ink, 255 = paper) with a paper border of `quiet_px`
// symbol pixels into `image` through `symbol_to_image`, ink and paper at the given grey levels.
// When `visible_columns` is given (one flag per image column), only flagged columns are
// painted (the rest is hidden behind something). Returns the image area painted (may be empty).
cv::Rect drawSymbol(cv::Mat& image, const cv::Mat& symbol, int quiet_px,
                    const cv::Matx33d& symbol_to_image, double ink = 30, double paper = 210,
                    const std::vector<std::uint8_t>* visible_columns = nullptr);

} // namespace waymark
