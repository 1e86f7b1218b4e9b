#pragma once

#include "camera/camera_model.hpp"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace waymark {

// Renders a chessboard of `cols` x `rows` inner corners and `square_m` squares (with a white
// border one square wide) at `camera_from_board` (board frame: origin at the first inner
// corner, x along a row, y down the columns, z into the board) through `camera`, distortion
// included, on a dark background. Returns an 8-bit grey image of the camera's size.
cv::Mat renderChessboard(int cols, int rows, double square_m,
                         const Eigen::Isometry3d& camera_from_board,
                         const CameraIntrinsics& camera);

} // namespace waymark
