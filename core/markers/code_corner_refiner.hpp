#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>

namespace waymark {

// Refines a DataMatrix symbol's 4 corners (DetectedCode order: L corner, end of the bottom
// solid bar, opposite corner, end of the left solid bar) to sub-pixel accuracy: edge points
// found across the two solid bars and the dark modules of the two timing sides, a line fitted
// per side, corners at the lines' intersections. `rows` x `cols` are the symbol's modules.
// Returns the input corners when a side has too few edge points or a corner would move by
// more than one module (libdmtx's corners are off by a fraction of a module).
std::array<Eigen::Vector2d, 4> refineCodeCorners(const cv::Mat& gray,
                                                 const std::array<Eigen::Vector2d, 4>& corners,
                                                 int rows, int cols);

} // namespace waymark
