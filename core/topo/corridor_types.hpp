#pragma once

#include <array>
#include <string>

namespace waymark {

// The eight corridor types of the paper (Fig. 2): bit 2 = an outlet on the left, bit 1 = in
// front, bit 0 = on the right; Y0 is a dead end, Y2 a straight corridor, Y7 a crossroad.
using CorridorType = int; // 0..7

// One observation's features, left / front / right: 1 an outlet, 0 none, -1 not confidently
// observed (paper §II-B, Table II).
using FeatureVector = std::array<int, 3>;

// Returns "Y0" .. "Y7".
std::string corridorTypeName(CorridorType type);

// Returns the type of outlets (left, front, right), each true or false.
inline CorridorType corridorType(bool left, bool front, bool right) {
    return (left ? 4 : 0) | (front ? 2 : 0) | (right ? 1 : 0);
}

} // namespace waymark
