// The marker map reader (waymark-marker-map): refuses with InputError or reads back what it writes.
#include "fuzz_support.hpp"
#include "markers/marker_map_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    fuzz::checkJsonReader(
        fuzz::text(data, size),
        [](const nlohmann::ordered_json& j, const std::string& source) {
            return parseMarkerMap(j, source);
        },
        [](const auto& parsed) { return markerMapToJson(parsed); });
    return 0;
}
