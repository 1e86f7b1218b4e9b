#pragma once
// RAII holders of libdmtx objects, private to core/markers.

#include <dmtx.h>

#include <algorithm>
#include <string>

namespace waymark {

// FNC1 is decoded as GS (ASCII 29), the GS1 field separator (DmtxPropFnc1).
inline constexpr int kDmtxGroupSeparator = 0x1D;

// Returns a decoded message's text, byte for byte, without a leading FNC1 (it only flags GS1
// data; it is not part of the text).
inline std::string messageLabel(const DmtxMessage& message) {
    std::string label(reinterpret_cast<const char*>(message.output),
                      size_t(std::max(0, message.outputIdx)));
    if (!label.empty() && label[0] == char(kDmtxGroupSeparator))
        label.erase(0, 1);
    return label;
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
