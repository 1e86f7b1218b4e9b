// The lights mission reader (waymark-mission): refuses with InputError or reads back what it
// writes.
#include "fuzz_support.hpp"
#include "route/route.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    fuzz::checkJsonReader(
        fuzz::text(data, size),
        [](const nlohmann::ordered_json& j, const std::string& source) {
            return parseMission(j, source);
        },
        [](const auto& parsed) { return missionToJson(parsed); });
    return 0;
}
