#include "lights/light_detector.hpp"

#include "geometry/angles.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

namespace waymark {

const char* toString(DetectionOutcome outcome) {
    switch (outcome) {
    case DetectionOutcome::Found:
        return "found";
    case DetectionOutcome::NoContrast:
        return "no contrast";
    case DetectionOutcome::TooFewPixels:
        return "too few bright pixels";
    case DetectionOutcome::TooManyPixels:
        return "too many bright pixels";
    case DetectionOutcome::TouchesBorder:
        return "touches the border";
    case DetectionOutcome::NotElongated:
        return "not elongated";
    }
    return "?";
}

DetectionResult detectLight(const cv::Mat& gray, const CameraIntrinsics& camera,
                            const LightDetectorParams& params) {
    if (gray.empty() || gray.type() != CV_8UC1)
        throw std::invalid_argument("detectLight: expected a non-empty 8-bit grey image");
    DetectionResult result;

    cv::Mat binary;
    const double threshold =
        cv::threshold(gray, binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    // Otsu always splits the histogram; on a frame without a light it splits the noise, so the
    // two classes must also be far apart.
    const double bright = cv::mean(gray, binary)[0];
    cv::Mat darkMask;
    cv::bitwise_not(binary, darkMask);
    const double dark = cv::mean(gray, darkMask)[0];
    if (bright - dark < params.min_contrast)
        return result;

    const int count = cv::countNonZero(binary);
    if (count < params.min_pixels) {
        result.outcome = DetectionOutcome::TooFewPixels;
        return result;
    }
    if (count > params.max_bright_fraction * static_cast<double>(gray.total())) {
        result.outcome = DetectionOutcome::TooManyPixels;
        return result;
    }

    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
    int best = -1, bestArea = 0;
    for (int i = 1; i < n; ++i) {
        const int area = stats.at<int>(i, cv::CC_STAT_AREA);
        if (area > bestArea)
            bestArea = area, best = i;
    }
    if (best < 0 || bestArea < params.min_pixels) {
        result.outcome = DetectionOutcome::TooFewPixels;
        return result;
    }
    const int left = stats.at<int>(best, cv::CC_STAT_LEFT),
              top = stats.at<int>(best, cv::CC_STAT_TOP);
    const int w = stats.at<int>(best, cv::CC_STAT_WIDTH),
              h = stats.at<int>(best, cv::CC_STAT_HEIGHT);
    const bool touches = left == 0 || top == 0 || left + w >= gray.cols || top + h >= gray.rows;

    // Moments of the undistorted outline (Green's theorem) measure the shape the ceiling has,
    // not the one the lens bent.
    const cv::Mat blob = (labels == best);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(blob, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    size_t biggest = 0;
    for (size_t i = 1; i < contours.size(); ++i)
        if (contours[i].size() > contours[biggest].size())
            biggest = i;
    std::vector<cv::Point2d> outline(contours[biggest].begin(), contours[biggest].end());
    const auto ideal = undistortPixels(outline, camera);
    std::vector<cv::Point2f> idealF(ideal.begin(), ideal.end());
    const cv::Moments m = cv::moments(idealF);
    if (m.m00 <= 0) {
        result.outcome = DetectionOutcome::TooFewPixels;
        return result;
    }
    const double mu20 = m.mu20 / m.m00, mu02 = m.mu02 / m.m00, mu11 = m.mu11 / m.m00;
    const double common = std::sqrt(4 * mu11 * mu11 + (mu20 - mu02) * (mu20 - mu02));
    const double major = 0.5 * (mu20 + mu02 + common), minor = 0.5 * (mu20 + mu02 - common);
    const double elongation = minor > 0 ? std::sqrt(major / minor) : 1e9;
    if (!touches && elongation < params.min_elongation) {
        result.outcome = DetectionOutcome::NotElongated;
        return result;
    }
    LightDetection light;
    // Outline pixel centres sit half a pixel inside the true edge: that shrinks the area but
    // leaves centroid and orientation unbiased.
    light.centroid_px = {m.m10 / m.m00, m.m01 / m.m00};
    light.angle_image = wrapHalfTurn(0.5 * std::atan2(2 * mu11, mu20 - mu02));
    light.area_px = m.m00;
    light.elongation = elongation;
    light.threshold = static_cast<int>(threshold);
    if (touches) {
        // The centroid would be biased toward the frame: not a light position, but the axis holds.
        result.outcome = DetectionOutcome::TouchesBorder;
        result.edge = light;
        if (elongation >= params.partial_min_elongation)
            result.partial = light;
        return result;
    }
    result.outcome = DetectionOutcome::Found;
    result.light = light;
    return result;
}

} // namespace waymark
