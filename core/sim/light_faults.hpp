#pragma once

#include "sim/scenario.hpp"

#include <set>
#include <string>

namespace waymark {

// Returns the world lights that are dark while a scenario's routes are driven: those listed in
// `faults.lights_off`, plus round(fraction * the others) drawn from the others with `seed`
// (the same seed always darkens the same lights).
std::set<std::string> darkLights(const World& world, const FaultSpec& faults, unsigned seed);

// Returns `world` without the lights in `dark` (what the ceiling camera renders).
World withLightsOff(const World& world, const std::set<std::string>& dark);

} // namespace waymark
