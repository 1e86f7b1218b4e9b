#include "sim/code_render.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace waymark {
namespace {

cv::Point2d apply(const cv::Matx33d& h, double x, double y) {
    const cv::Vec3d p = h * cv::Vec3d(x, y, 1.0);
    return {p[0] / p[2], p[1] / p[2]};
}

} // namespace

cv::Matx33d codeHomography(cv::Size symbol_px, double size_m,
                           const Eigen::Isometry3d& camera_from_code,
                           const CameraIntrinsics& camera) {
    // Symbol pixel edge (u, v) -> code plane (x, y) in metres: centred, y up.
    const double sx = size_m / symbol_px.width, sy = size_m / symbol_px.height;
    const Eigen::Matrix3d toPlane =
        (Eigen::Matrix3d() << sx, 0, -0.5 * size_m, 0, -sy, 0.5 * size_m, 0, 0, 1).finished();
    const Eigen::Matrix3d r = camera_from_code.linear();
    Eigen::Matrix3d rt;
    rt << r.col(0), r.col(1), camera_from_code.translation();
    Eigen::Matrix3d k;
    k << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1;
    // The camera matrix puts pixel centres at integers; these homographies use edges.
    const Eigen::Matrix3d centresToEdges =
        (Eigen::Matrix3d() << 1, 0, 0.5, 0, 1, 0.5, 0, 0, 1).finished();
    const Eigen::Matrix3d h = centresToEdges * k * rt * toPlane;
    cv::Matx33d out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            out(i, j) = h(i, j);
    return out;
}

std::array<Eigen::Vector2d, 4> symbolCorners(cv::Size symbol_px,
                                             const cv::Matx33d& symbol_to_image) {
    const double w = symbol_px.width, h = symbol_px.height;
    const double src[4][2] = {{0, h}, {w, h}, {w, 0}, {0, 0}};
    std::array<Eigen::Vector2d, 4> out;
    for (size_t i = 0; i < 4; ++i) {
        const cv::Point2d p = apply(symbol_to_image, src[i][0], src[i][1]);
        out[i] = {p.x - 0.5, p.y - 0.5}; // edges -> centres
    }
    return out;
}

cv::Rect drawSymbol(cv::Mat& image, const cv::Mat& symbol, int quiet_px,
                    const cv::Matx33d& symbol_to_image, double ink, double paper,
                    const std::vector<std::uint8_t>* visible_columns) {
    const int q = std::max(0, quiet_px);
    const double w = symbol.cols, h = symbol.rows, qd = q;
    // Where the paper (symbol plus border) lands; the painted area is its bounding box.
    double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
    const double px[4][2] = {{-qd, -qd}, {w + qd, -qd}, {w + qd, h + qd}, {-qd, h + qd}};
    for (const auto& c : px) {
        const cv::Vec3d p = symbol_to_image * cv::Vec3d(c[0], c[1], 1.0);
        if (p[2] <= 1e-9)
            return {}; // behind the camera: not drawable as a homography
        x0 = std::min(x0, p[0] / p[2]);
        y0 = std::min(y0, p[1] / p[2]);
        x1 = std::max(x1, p[0] / p[2]);
        y1 = std::max(y1, p[1] / p[2]);
    }
    const cv::Rect whole(0, 0, image.cols, image.rows);
    const cv::Rect roi = cv::Rect(cv::Point(int(std::floor(x0)), int(std::floor(y0))),
                                  cv::Point(int(std::ceil(x1)) + 1, int(std::ceil(y1)) + 1)) &
                         whole;
    if (roi.empty())
        return {};
    // The padded sheet at the requested grey levels.
    cv::Mat sheet;
    cv::copyMakeBorder(symbol, sheet, q, q, q, q, cv::BORDER_CONSTANT, cv::Scalar(255));
    sheet.convertTo(sheet, CV_8U, (paper - ink) / 255.0, ink);
    // Sheet pixel (i, j) has its centre at symbol edge coordinate (i - q + 0.5, j - q + 0.5);
    // the ROI's pixel centres are at image edge coordinate (x - roi.x + 0.5).
    const cv::Matx33d sheetToSymbol(1, 0, 0.5 - q, 0, 1, 0.5 - q, 0, 0, 1);
    const cv::Matx33d imageToRoi(1, 0, -0.5 - roi.x, 0, 1, -0.5 - roi.y, 0, 0, 1);
    const cv::Matx33d m = imageToRoi * symbol_to_image * sheetToSymbol;
    // The sheet and its coverage are warped separately and the sheet pasted where it covers
    // more than half a pixel: no dark fringe from interpolating with the outside.
    cv::Mat patch, cover;
    cv::warpPerspective(sheet, patch, m, roi.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::warpPerspective(cv::Mat(sheet.size(), CV_8UC1, cv::Scalar(255)), cover, m, roi.size(),
                        cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::Mat paste = cover > 128;
    if (visible_columns)
        for (int x = 0; x < roi.width; ++x)
            if (!(*visible_columns)[size_t(roi.x + x)])
                paste.col(x).setTo(0);
    cv::Mat target = image(roi);
    patch.copyTo(target, paste);
    return roi;
}

} // namespace waymark
