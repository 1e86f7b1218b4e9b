#pragma once

#include "camera/camera_model.hpp"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <optional>
#include <string>

namespace waymark {

struct LightDetectorParams {
    int min_pixels = 120;                // bright pixels needed for a light (paper §3)
    double max_bright_fraction = 0.25;   // more than this is glare or an over-exposed frame
    double min_contrast = 40.0;          // grey levels between the bright and dark class means
    double min_elongation = 2.0;         // a tube is long: ratio of its principal axes
    double partial_min_elongation = 3.0; // a tube cut by the border still gives its axis when
                                         // what is seen of it is this elongated
};

// Why a frame holds no light, or that it holds one.
enum class DetectionOutcome {
    Found,
    NoContrast,
    TooFewPixels,
    TooManyPixels,
    TouchesBorder,
    NotElongated
};

// Returns a short English name of the outcome, for logs.
const char* toString(DetectionOutcome outcome);

// One light found in an image, in undistorted (ideal pinhole) pixel coordinates.
struct LightDetection {
    Eigen::Vector2d centroid_px;
    double angle_image = 0.0; // principal axis in image axes, modulo pi, in [-pi/2, pi/2)
    double area_px = 0.0;     // area of the undistorted outline
    double elongation = 0.0;  // ratio of the principal axes' lengths
    int threshold = 0;        // the histogram-based threshold used for this image
};

struct DetectionResult {
    DetectionOutcome outcome = DetectionOutcome::NoContrast;
    std::optional<LightDetection> light;
    // TouchesBorder: the part of the tube inside the frame, when elongated enough. Its centroid
    // lies on the tube's axis but up to half a tube length from its centre; its angle is the
    // axis. Navigation uses it for the heading and the offset across the tube only.
    std::optional<LightDetection> partial;
    // TouchesBorder: what is seen of the tube however short (no axis to trust). Its centroid
    // says on which side of the frame, and at least how far, the light lies: navigation pulls
    // the position toward it so that the next frames see the tube whole.
    std::optional<LightDetection> edge;
};

// Finds the ceiling light in an 8-bit grey image as paper §3 describes: a histogram-based
// (Otsu) threshold computed for this image, a minimum count of bright pixels, a shape that must
// not touch the border, then centroid and orientation (modulo pi) from the moments of the
// outline after undistortion.
DetectionResult detectLight(const cv::Mat& gray, const CameraIntrinsics& camera,
                            const LightDetectorParams& params = {});

} // namespace waymark
