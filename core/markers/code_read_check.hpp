#pragma once

#include "markers/code_detector.hpp"

#include <opencv2/core.hpp>

namespace waymark {

// Returns whether a second, independent reading of `code` agrees with it: the module grid is
// sampled from `gray` through the homography of the code's (refined) corners, thresholded
// between the finder bars' dark and the timing pattern's light modules, the finder pattern
// checked (solid L, alternating timing sides, at most `max_finder_errors` modules off), then
// the clean symbol is rendered and decoded by libdmtx; the label and the symbol size must be
// the same. A grid libdmtx fitted wrong (a misread) fails one test or the other.
bool confirmCodeRead(const cv::Mat& gray, const DetectedCode& code, int max_finder_errors = 2);

} // namespace waymark
