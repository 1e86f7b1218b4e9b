#pragma once
// RAII holders of libdmtx objects, private to core/markers.

#include "markers/code_text.hpp"

#include <dmtx.h>

#include <algorithm>
#include <string>

namespace waymark {

// FNC1 is decoded as GS (ASCII 29), the GS1 field separator (DmtxPropFnc1).
inline constexpr int kDmtxGroupSeparator = 0x1D;

// Returns the text of a message libdmtx decoded in a symbol of size index `sizeIdx`, from its
// corrected data codewords (code_text.hpp): byte for byte without an ECI, UTF-8 with one; a
// leading FNC1 only flags GS1 data and is not in the text. `error` is set when the codewords are
// no valid data stream, whatever libdmtx made of them.
inline CodeText messageText(const DmtxMessage& message, int sizeIdx) {
    const int words = dmtxGetSymbolAttribute(DmtxSymAttribSymbolDataWords, sizeIdx);
    if (words <= 0 || size_t(words) > message.codeSize || !message.code) {
        CodeText bad;
        bad.error = "no data codewords";
        return bad;
    }
    return decodeCodeText(std::vector<std::uint8_t>(message.code, message.code + words));
}

// libdmtx's image and decoder, freed on every path out of a decode attempt.
struct DmtxSession {
    DmtxImage* image = nullptr;
    DmtxDecode* decode = nullptr;
    DmtxSession() = default;
    DmtxSession(const DmtxSession&) = delete;
    DmtxSession& operator=(const DmtxSession&) = delete;
    ~DmtxSession() {
        if (decode)
            dmtxDecodeDestroy(&decode);
        if (image)
            dmtxImageDestroy(&image);
    }
};

// One region libdmtx found.
struct RegionGuard {
    DmtxRegion* region;
    ~RegionGuard() {
        if (region)
            dmtxRegionDestroy(&region);
    }
};

// One message libdmtx decoded.
struct MessageGuard {
    DmtxMessage* message;
    ~MessageGuard() {
        if (message)
            dmtxMessageDestroy(&message);
    }
};

} // namespace waymark
