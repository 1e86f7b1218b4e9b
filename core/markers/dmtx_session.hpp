#pragma once
// RAII holders of libdmtx objects, private to core/markers.

#include <dmtx.h>

namespace waymark {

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
