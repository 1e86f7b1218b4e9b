#include "vda5050/vda_error.hpp"

namespace waymark::vda {

nlohmann::ordered_json errorToJson(const VdaError& error) {
    nlohmann::ordered_json refs = nlohmann::ordered_json::array();
    for (const auto& [key, value] : error.references)
        refs.push_back({{"referenceKey", key}, {"referenceValue", value}});
    return {{"errorType", error.type},
            {"errorReferences", refs},
            {"errorDescription", error.description},
            {"errorLevel", error.fatal ? "FATAL" : "WARNING"}};
}

} // namespace waymark::vda
