#include "markers/code_encoder.hpp"

#include <memory>
#include <stdexcept>

#include <dmtx.h>

namespace waymark {

namespace {

// libdmtx's size index for a square symbol of `side` modules, or DmtxSymbolSquareAuto.
int sizeRequest(int side) {
    if (side == 0)
        return DmtxSymbolSquareAuto;
    for (int idx = DmtxSymbol10x10; idx <= DmtxSymbol144x144; ++idx)
        if (dmtxGetSymbolAttribute(DmtxSymAttribSymbolRows, idx) == side)
            return idx;
    throw std::invalid_argument("no square DataMatrix symbol has " + std::to_string(side) +
                                " modules per side");
}

struct EncodeDeleter {
    void operator()(DmtxEncode* enc) const { dmtxEncodeDestroy(&enc); }
};

} // namespace

CodeModules encodeDataMatrix(const std::string& label, int symbol_size) {
    if (label.empty())
        throw std::invalid_argument("a code label cannot be empty");
    std::unique_ptr<DmtxEncode, EncodeDeleter> enc(dmtxEncodeCreate());
    if (!enc)
        throw std::runtime_error("libdmtx could not create an encoder");
    dmtxEncodeSetProp(enc.get(), DmtxPropSizeRequest, sizeRequest(symbol_size));
    std::vector<unsigned char> bytes(label.begin(), label.end());
    if (dmtxEncodeDataMatrix(enc.get(), static_cast<int>(bytes.size()), bytes.data()) == DmtxFail)
        throw std::invalid_argument(
            "label \"" + label + "\" does not fit a " +
            (symbol_size ? std::to_string(symbol_size) + "x" + std::to_string(symbol_size)
                         : std::string("square")) +
            " DataMatrix symbol");
    const int size_idx = enc->region.sizeIdx;
    CodeModules out;
    out.rows = dmtxGetSymbolAttribute(DmtxSymAttribSymbolRows, size_idx);
    out.cols = dmtxGetSymbolAttribute(DmtxSymAttribSymbolCols, size_idx);
    out.dark.resize(static_cast<size_t>(out.rows * out.cols));
    // libdmtx counts symbol rows from the bottom; the grid here is counted from the top.
    for (int r = 0; r < out.rows; ++r)
        for (int c = 0; c < out.cols; ++c)
            out.dark[static_cast<size_t>(r * out.cols + c)] =
                (dmtxSymbolModuleStatus(enc->message, size_idx, out.rows - 1 - r, c) &
                 DmtxModuleOnRGB)
                    ? 1
                    : 0;
    return out;
}

cv::Mat renderCodeModules(const CodeModules& modules, int module_px, int quiet_modules) {
    if (module_px < 1)
        throw std::invalid_argument("module_px must be at least 1");
    const int q = std::max(0, quiet_modules);
    cv::Mat img((modules.rows + 2 * q) * module_px, (modules.cols + 2 * q) * module_px, CV_8UC1,
                cv::Scalar(255));
    for (int r = 0; r < modules.rows; ++r)
        for (int c = 0; c < modules.cols; ++c)
            if (modules.isDark(r, c))
                img(cv::Rect((c + q) * module_px, (r + q) * module_px, module_px, module_px))
                    .setTo(0);
    return img;
}

} // namespace waymark
