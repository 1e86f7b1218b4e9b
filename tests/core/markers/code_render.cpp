#include "code_render.hpp"

#include <dmtx.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include <random>
#include <stdexcept>

namespace waymark::testing {

SymbolImage encodeSymbol(const std::string& text, int sizeIdx, int module_px) {
    DmtxEncode* enc = dmtxEncodeCreate();
    dmtxEncodeSetProp(enc, DmtxPropPixelPacking, DmtxPack8bppK);
    dmtxEncodeSetProp(enc, DmtxPropSizeRequest, sizeIdx);
    dmtxEncodeSetProp(enc, DmtxPropModuleSize, module_px);
    dmtxEncodeSetProp(enc, DmtxPropMarginSize, 0);
    std::string copy = text;
    if (dmtxEncodeDataMatrix(enc, int(copy.size()),
                             reinterpret_cast<unsigned char*>(copy.data())) == DmtxFail) {
        dmtxEncodeDestroy(&enc);
        throw std::runtime_error("libdmtx cannot encode '" + text + "' at this size");
    }
    const int w = dmtxImageGetProp(enc->image, DmtxPropWidth);
    const int h = dmtxImageGetProp(enc->image, DmtxPropHeight);
    SymbolImage out;
    // DmtxFlipNone: memory rows run top-down like an OpenCV image.
    out.pixels = cv::Mat(h, w, CV_8UC1, enc->image->pxl).clone();
    out.cols = w / module_px;
    out.rows = h / module_px;
    dmtxEncodeDestroy(&enc);
    return out;
}

RenderedCode renderSymbol(const SymbolImage& symbol, const cv::Matx33d& symbolToImage,
                          cv::Size size, int quiet_modules, double blur_sigma, double noise_sd,
                          unsigned seed) {
    const int module = symbol.pixels.cols / symbol.cols;
    const int q = quiet_modules * module;
    cv::Mat padded;
    cv::copyMakeBorder(symbol.pixels, padded, q, q, q, q, cv::BORDER_CONSTANT, cv::Scalar(255));
    // Symbol coordinates have their origin on the top-left edge; padded pixel (i, j) has its
    // centre at symbol coordinate (i - q + 0.5, j - q + 0.5).
    const cv::Matx33d paddedToSymbol(1, 0, 0.5 - q, 0, 1, 0.5 - q, 0, 0, 1);
    const cv::Matx33d imageCentres(1, 0, -0.5, 0, 1, -0.5, 0, 0, 1); // edges -> centres
    const cv::Matx33d h = imageCentres * symbolToImage * paddedToSymbol;

    cv::Mat image(size, CV_8UC1);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            image.at<uchar>(y, x) =
                cv::saturate_cast<uchar>(110 + 60.0 * x / size.width + 30.0 * y / size.height);
    cv::Mat mask(padded.size(), CV_8UC1, cv::Scalar(255)), warped, warpedMask;
    cv::warpPerspective(padded, warped, h, size, cv::INTER_AREA);
    cv::warpPerspective(mask, warpedMask, h, size, cv::INTER_LINEAR);
    // Paper white is not 255 and ink not 0 under room light.
    warped.convertTo(warped, CV_8U, 180.0 / 255.0, 30);
    warped.copyTo(image, warpedMask > 128);
    if (blur_sigma > 0)
        cv::GaussianBlur(image, image, cv::Size(), blur_sigma);
    if (noise_sd > 0) {
        cv::Mat noise(size, CV_16SC1);
        cv::theRNG().state = seed;
        cv::randn(noise, 0, noise_sd);
        cv::Mat sum;
        image.convertTo(sum, CV_16SC1);
        sum += noise;
        sum.convertTo(image, CV_8U);
    }

    RenderedCode out;
    out.image = image;
    const double W = symbol.pixels.cols, H = symbol.pixels.rows;
    const double src[4][2] = {{0, H}, {W, H}, {W, 0}, {0, 0}};
    for (int i = 0; i < 4; ++i) {
        const cv::Vec3d p = imageCentres * symbolToImage * cv::Vec3d(src[i][0], src[i][1], 1);
        out.corners[size_t(i)] = {p[0] / p[2], p[1] / p[2]};
    }
    return out;
}

cv::Matx33d codeHomography(const SymbolImage& symbol, double size_m,
                           const Eigen::Isometry3d& camera_from_code,
                           const CameraIntrinsics& camera) {
    // Symbol pixel (u, v) -> code plane (x, y) in metres: centred, y up.
    const double s = size_m / symbol.pixels.cols;
    const Eigen::Matrix3d toPlane =
        (Eigen::Matrix3d() << s, 0, -0.5 * size_m, 0, -s, 0.5 * size_m, 0, 0, 1).finished();
    const Eigen::Matrix3d r = camera_from_code.linear();
    Eigen::Matrix3d rt;
    rt << r.col(0), r.col(1), camera_from_code.translation();
    Eigen::Matrix3d k;
    k << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1;
    // The camera matrix works with pixel centres at integers; our homographies use edges.
    const Eigen::Matrix3d centresToEdges =
        (Eigen::Matrix3d() << 1, 0, 0.5, 0, 1, 0.5, 0, 0, 1).finished();
    const Eigen::Matrix3d h = centresToEdges * k * rt * toPlane;
    cv::Matx33d out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            out(i, j) = h(i, j);
    return out;
}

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

} // namespace waymark::testing
