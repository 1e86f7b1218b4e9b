#include "markers/code_rectify.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace waymark {
namespace {

// The blob's outline as four corners (clockwise on screen from the top-left), or nothing.
bool quadOf(const std::vector<cv::Point>& contour, std::vector<cv::Point2f>& quad) {
    std::vector<cv::Point> hull, poly;
    cv::convexHull(contour, hull);
    const double perimeter = cv::arcLength(hull, true);
    // The least simplification that leaves four corners: rounded corners need a few percent.
    for (double eps = 0.01; eps < 0.15; eps += 0.005) {
        cv::approxPolyDP(hull, poly, eps * perimeter, true);
        if (poly.size() <= 4)
            break;
    }
    if (poly.size() != 4)
        return false;
    cv::Point2f c(0, 0);
    for (const auto& p : poly)
        c += cv::Point2f(p);
    c *= 0.25f;
    quad.assign(poly.begin(), poly.end());
    // Image y points down: ascending atan2 runs top-left, top-right, bottom-right, bottom-left.
    std::sort(quad.begin(), quad.end(), [&](const cv::Point2f& a, const cv::Point2f& b) {
        return std::atan2(a.y - c.y, a.x - c.x) < std::atan2(b.y - c.y, b.x - c.x);
    });
    // A code's outline is roughly square even in perspective: reject slivers.
    double lo = 1e18, hi = 0;
    for (size_t i = 0; i < 4; ++i) {
        const cv::Point2f d = quad[(i + 1) % 4] - quad[i];
        const double len = std::hypot(d.x, d.y);
        lo = std::min(lo, len);
        hi = std::max(hi, len);
    }
    return hi > 0 && lo / hi > 0.3;
}

} // namespace

std::vector<RectifiedCrop> rectifyRegion(const cv::Mat& gray, const cv::Rect& roi, int side_px,
                                         int max_tries) {
    std::vector<RectifiedCrop> out;
    const cv::Rect box = roi & cv::Rect(0, 0, gray.cols, gray.rows);
    if (box.width < 12 || box.height < 12 || side_px < 12)
        return out;
    // A light border so that a code touching the region's edge is still one closed blob.
    const int pad = std::max(4, std::max(box.width, box.height) / 8);
    double lo = 0, hi = 255;
    cv::minMaxLoc(gray(box), &lo, &hi);
    cv::Mat padded; // a light quiet zone, as printed codes have
    cv::copyMakeBorder(gray(box), padded, pad, pad, pad, pad, cv::BORDER_CONSTANT, cv::Scalar(hi));
    cv::Mat dark;
    cv::threshold(padded, dark, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);

    const int margin = std::max(4, side_px / 10);
    const std::vector<cv::Point2f> square{{float(margin), float(margin)},
                                          {float(margin + side_px), float(margin)},
                                          {float(margin + side_px), float(margin + side_px)},
                                          {float(margin), float(margin + side_px)}};
    std::vector<std::vector<cv::Point2f>> seen;
    // Closing fuses the modules into one blob: small for fine symbols, larger for coarse ones.
    for (const int k : {3, 9, 15}) {
        if (int(out.size()) >= max_tries)
            break;
        cv::Mat closed;
        cv::morphologyEx(dark, closed, cv::MORPH_CLOSE,
                         cv::getStructuringElement(cv::MORPH_RECT, {k, k}));
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(closed, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
        if (contours.empty())
            continue;
        const auto largest =
            std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
                return cv::contourArea(a) < cv::contourArea(b);
            });
        if (cv::contourArea(*largest) < 0.05 * box.area())
            continue;
        std::vector<cv::Point2f> quad;
        if (!quadOf(*largest, quad))
            continue;
        const bool again = std::any_of(seen.begin(), seen.end(), [&](const auto& q) {
            for (size_t i = 0; i < 4; ++i)
                if (std::hypot(q[i].x - quad[i].x, q[i].y - quad[i].y) > 1.5)
                    return false;
            return true;
        });
        if (again)
            continue;
        seen.push_back(quad);
        const cv::Matx33d h = cv::getPerspectiveTransform(quad, square);
        RectifiedCrop r;
        cv::warpPerspective(padded, r.image, h, {side_px + 2 * margin, side_px + 2 * margin},
                            cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(hi));
        const cv::Matx33d shift(1, 0, box.x - pad, 0, 1, box.y - pad, 0, 0, 1);
        r.toImage = shift * h.inv();
        out.push_back(std::move(r));
    }
    return out;
}

} // namespace waymark
