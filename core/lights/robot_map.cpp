#include "lights/robot_map.hpp"

namespace waymark {

const RobotMapLight* RobotMap::findLight(const std::string& id) const {
    for (const auto& l : lights)
        if (l.id == id)
            return &l;
    return nullptr;
}

} // namespace waymark
