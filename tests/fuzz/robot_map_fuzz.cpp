// The robot map reader (waymark-robot-map): refuses with InputError or reads back what it writes.
#include "fuzz_support.hpp"
#include "lights/robot_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    fuzz::checkJsonReader(
        fuzz::text(data, size),
        [](const nlohmann::ordered_json& j, const std::string& source) {
            return parseRobotMap(j, source);
        },
        [](const auto& parsed) { return robotMapToJson(parsed); });
    return 0;
}
