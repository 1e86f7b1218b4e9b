#include "topo/corridor_types.hpp"

namespace waymark {

std::string corridorTypeName(CorridorType type) {
    return "Y" + std::to_string(type);
}

} // namespace waymark
