#pragma once
// Symbols in strong perspective (a code on a phone lying on a table, a label seen at a slant)
// defeat libdmtx's own grid fit: it models a parallelogram. Warping the region so the code's
// dark blob becomes a square gives libdmtx an upright symbol to read.

#include <opencv2/core.hpp>

#include <vector>

namespace waymark {

// A region warped so that a code-like blob's four corners sit on a square.
struct RectifiedCrop {
    cv::Mat image; // 8-bit grey, the square and a light margin around it
    cv::Matx33d
        toImage; // homography from `image` pixels to full-image pixels (centres at integers)
};

// Returns the rectifications of the largest dark blob in `roi` of an 8-bit grey image, one per
// closing size that gives a distinct quadrilateral (at most `max_tries`), each warped to a
// square of `side_px` pixels plus a tenth of that as margin. Empty when no blob has four clear
// corners. Work is bounded by the roi's size: Otsu, a closing and contours per try.
std::vector<RectifiedCrop> rectifyRegion(const cv::Mat& gray, const cv::Rect& roi, int side_px,
                                         int max_tries = 2);

} // namespace waymark
