// The world reader (waymark-world): refuses with InputError or reads back what it writes.
#include "fuzz_support.hpp"
#include "sim/world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    fuzz::checkJsonReader(
        fuzz::text(data, size),
        [](const nlohmann::ordered_json& j, const std::string& source) {
            return parseWorld(j, source);
        },
        [](const auto& parsed) { return worldToOrderedJson(parsed); });
    return 0;
}
