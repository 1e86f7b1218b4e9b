#pragma once

#include "sim/world.hpp"

namespace waymark::testing {

// Returns a world holding one 1.2 m tube at (x, y) oriented theta, under a 2.6 m ceiling.
inline World oneLight(double x, double y, double theta) {
    World w;
    w.ceiling.height = 2.6;
    w.lights.push_back({"L1", x, y, theta, 1.2, 0.15});
    return w;
}

} // namespace waymark::testing
