// The scenario reader (waymark-scenario, every modality) refuses with InputError or reads.
// Relative world paths resolve against resources/scenarios, so the corpus's scenarios load the
// real sample worlds.
#include "fuzz_support.hpp"
#include "sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    nlohmann::ordered_json doc;
    try {
        doc = parseOrderedJsonText(fuzz::text(data, size), "fuzz");
        (void)parseScenario(doc, "fuzz", WAYMARK_SOURCE_DIR "/resources/scenarios");
    } catch (const InputError&) {
    }
    return 0;
}
