// The topological map reader (waymark-topo-map): refuses with InputError or reads back what it
// writes, map id included.
#include "fuzz_support.hpp"
#include "topo/topo_map_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    struct Read {
        TopoMap map;
        std::string id;
    };
    fuzz::checkJsonReader(
        fuzz::text(data, size),
        [](const nlohmann::ordered_json& j, const std::string& source) {
            Read r;
            r.map = parseTopoMap(j, source, r.id);
            return r;
        },
        [](const Read& r) { return topoMapToJson(r.map, r.id); });
    return 0;
}
