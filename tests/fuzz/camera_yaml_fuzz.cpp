// The camera calibration reader (OpenCV FileStorage YAML): refuses with InputError or gives
// intrinsics with a positive image size.
#include "camera/camera_calibration.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    try {
        const CameraIntrinsics c = parseCameraYaml(fuzz::text(data, size), "fuzz");
        if (c.width <= 0 || c.height <= 0)
            fuzz::fail("a camera without an image size was accepted");
    } catch (const InputError&) {
    }
    return 0;
}
