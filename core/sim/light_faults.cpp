#include "sim/light_faults.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace waymark {

std::set<std::string> darkLights(const World& world, const FaultSpec& faults, unsigned seed) {
    std::set<std::string> dark(faults.lights_off.begin(), faults.lights_off.end());
    std::vector<std::string> others;
    for (const auto& l : world.lights)
        if (!dark.count(l.id))
            others.push_back(l.id);
    const auto count = static_cast<size_t>(std::lround(faults.lights_off_fraction * others.size()));
    // A partial Fisher-Yates shuffle with our own engine: std::shuffle's result differs between
    // standard libraries, and the same scenario must darken the same lights everywhere.
    std::mt19937 rng(seed);
    for (size_t i = 0; i < count && i < others.size(); ++i) {
        const size_t j = i + rng() % (others.size() - i);
        std::swap(others[i], others[j]);
        dark.insert(others[i]);
    }
    return dark;
}

World withLightsOff(const World& world, const std::set<std::string>& dark) {
    World lit = world;
    lit.lights.erase(std::remove_if(lit.lights.begin(), lit.lights.end(),
                                    [&](const WorldLight& l) { return dark.count(l.id) > 0; }),
                     lit.lights.end());
    return lit;
}

} // namespace waymark
