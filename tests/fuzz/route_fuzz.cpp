// The route reader (waymark-route): refuses with InputError or reads back what it writes.
#include "fuzz_support.hpp"
#include "route/route.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    fuzz::checkJsonReader(
        fuzz::text(data, size),
        [](const nlohmann::ordered_json& j, const std::string& source) {
            return parseRoute(j, source);
        },
        [](const auto& parsed) { return routeToJson(parsed); });
    return 0;
}
