// The user map reader (waymark-user-map): refuses with InputError or reads back what it writes.
#include "fuzz_support.hpp"
#include "lights/user_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    fuzz::checkJsonReader(
        fuzz::text(data, size),
        [](const nlohmann::ordered_json& j, const std::string& source) {
            return parseUserMap(j, source);
        },
        [](const auto& parsed) { return userMapToJson(parsed); });
    return 0;
}
