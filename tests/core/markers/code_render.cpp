#include "code_render.hpp"

#include "markers/code_encoder.hpp"
#include "sim/code_render.hpp"

#include <dmtx.h>
#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace waymark::testing {
namespace {

// libdmtx directly, for the rectangular sizes only (encodeDataMatrix makes square symbols).
SymbolImage encodeRectangular(const std::string& text, int sizeIdx, int module_px) {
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
    out.pixels = cv::Mat(h, w, CV_8UC1, enc->image->pxl).clone();
    out.cols = w / module_px;
    out.rows = h / module_px;
    dmtxEncodeDestroy(&enc);
    return out;
}

} // namespace

SymbolImage encodeSymbol(const std::string& text, int sizeIdx, int module_px) {
    int side = 0;
    if (sizeIdx != DmtxSymbolSquareAuto) {
        const int rows = dmtxGetSymbolAttribute(DmtxSymAttribSymbolRows, sizeIdx);
        const int cols = dmtxGetSymbolAttribute(DmtxSymAttribSymbolCols, sizeIdx);
        if (rows != cols)
            return encodeRectangular(text, sizeIdx, module_px);
        side = rows;
    }
    const CodeModules m = encodeDataMatrix(text, side);
    SymbolImage out;
    out.pixels = renderCodeModules(m, module_px, 0);
    out.rows = m.rows;
    out.cols = m.cols;
    return out;
}

RenderedCode renderSymbol(const SymbolImage& symbol, const cv::Matx33d& symbolToImage,
                          cv::Size size, int quiet_modules, double blur_sigma, double noise_sd,
                          unsigned seed) {
    cv::Mat image(size, CV_8UC1);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            image.at<uchar>(y, x) =
                cv::saturate_cast<uchar>(110 + 60.0 * x / size.width + 30.0 * y / size.height);
    const int module = symbol.pixels.cols / symbol.cols;
    // Paper white is not 255 and ink not 0 under room light.
    drawSymbol(image, symbol.pixels, quiet_modules * module, symbolToImage, 30, 210);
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
    return {image, symbolCorners(symbol.pixels.size(), symbolToImage)};
}

cv::Matx33d codeHomography(const SymbolImage& symbol, double size_m,
                           const Eigen::Isometry3d& camera_from_code,
                           const CameraIntrinsics& camera) {
    return waymark::codeHomography(symbol.pixels.size(), size_m, camera_from_code, camera);
}

Eigen::Isometry3d randomBoardPose(std::mt19937& rng, int cols, int rows, double square_m,
                                  double near, double far, double offset) {
    std::uniform_real_distribution<double> tilt(-0.5, 0.5), spin(-0.3, 0.3), dist(near, far),
        off(-offset, offset);
    const double w = (cols - 1) * square_m, h = (rows - 1) * square_m;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = (Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitX()) *
                  Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(spin(rng), Eigen::Vector3d::UnitZ()))
                     .toRotationMatrix();
    // Board centre placed on the optical axis (plus an offset), then the origin corner.
    const Eigen::Vector3d centre(off(rng), off(rng), dist(rng));
    t.translation() = centre - t.linear() * Eigen::Vector3d(0.5 * w, 0.5 * h, 0);
    return t;
}

} // namespace waymark::testing
