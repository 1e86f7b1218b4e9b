#include "sim/chessboard_render.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

namespace waymark {

cv::Mat renderChessboard(int cols, int rows, double square_m,
                         const Eigen::Isometry3d& camera_from_board,
                         const CameraIntrinsics& camera) {
    cv::Mat rvec, tvec;
    cv::Mat rot;
    cv::eigen2cv(Eigen::Matrix3d(camera_from_board.linear()), rot);
    cv::Rodrigues(rot, rvec);
    cv::eigen2cv(Eigen::Vector3d(camera_from_board.translation()), tvec);
    // Edges are sampled densely so that lens distortion bends them as a real lens would.
    const int samples = 12;
    auto outline = [&](double x0, double y0, double x1, double y1) {
        std::vector<cv::Point3d> pts;
        for (int i = 0; i < samples; ++i)
            pts.emplace_back(x0 + (x1 - x0) * i / samples, y0, 0);
        for (int i = 0; i < samples; ++i)
            pts.emplace_back(x1, y0 + (y1 - y0) * i / samples, 0);
        for (int i = 0; i < samples; ++i)
            pts.emplace_back(x1 - (x1 - x0) * i / samples, y1, 0);
        for (int i = 0; i < samples; ++i)
            pts.emplace_back(x0, y1 - (y1 - y0) * i / samples, 0);
        std::vector<cv::Point2d> img;
        cv::projectPoints(pts, rvec, tvec, cv::Mat(camera.cameraMatrix()), camera.distortion(),
                          img);
        std::vector<cv::Point> fixed; // 1/16 px precision through fillPoly's shift
        for (const auto& p : img)
            fixed.emplace_back(int(std::lround(p.x * 16)), int(std::lround(p.y * 16)));
        return fixed;
    };
    cv::Mat image(camera.height, camera.width, CV_8UC1, cv::Scalar(70));
    // Squares span -1..cols in x and -1..rows in y; the white border adds one more square.
    const double a = square_m;
    std::vector<std::vector<cv::Point>> paper{
        outline(-2 * a, -2 * a, (cols + 1) * a, (rows + 1) * a)};
    cv::fillPoly(image, paper, cv::Scalar(235), cv::LINE_AA, 4);
    for (int r = -1; r < rows; ++r)
        for (int c = -1; c < cols; ++c) {
            if (((r + c) & 1) != 0)
                continue;
            std::vector<std::vector<cv::Point>> sq{outline(c * a, r * a, (c + 1) * a, (r + 1) * a)};
            cv::fillPoly(image, sq, cv::Scalar(25), cv::LINE_AA, 4);
        }
    cv::GaussianBlur(image, image, cv::Size(), 0.7);
    return image;
}

} // namespace waymark
