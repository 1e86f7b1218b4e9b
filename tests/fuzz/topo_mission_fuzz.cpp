// The topological mission reader: refuses with InputError or reads back what it writes.
#include "fuzz_support.hpp"
#include "topo/topo_mission.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    fuzz::checkJsonReader(
        fuzz::text(data, size),
        [](const nlohmann::ordered_json& j, const std::string& source) {
            return parseTopoMission(j, source);
        },
        [](const auto& parsed) { return topoMissionToJson(parsed); });
    return 0;
}
