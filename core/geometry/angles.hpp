#pragma once

#include <cmath>
#include <numbers>

namespace waymark {

constexpr double kPi = std::numbers::pi;

// Returns `a` wrapped into [-pi, pi).
inline double wrapAngle(double a) {
    double w = std::fmod(a + kPi, 2.0 * kPi);
    if (w < 0.0)
        w += 2.0 * kPi;
    return w - kPi;
}

// Returns `a` modulo pi, wrapped into [-pi/2, pi/2): the orientation of a symmetric light.
inline double wrapHalfTurn(double a) {
    double w = std::fmod(a + kPi / 2.0, kPi);
    if (w < 0.0)
        w += kPi;
    return w - kPi / 2.0;
}

// Returns the signed smallest difference a - b, in [-pi, pi).
inline double angleDiff(double a, double b) {
    return wrapAngle(a - b);
}

// Returns the signed smallest difference a - b between two orientations modulo pi.
inline double halfTurnDiff(double a, double b) {
    return wrapHalfTurn(a - b);
}

// Returns the representative of orientation `a` (known modulo pi) closest to `reference`.
inline double resolveHalfTurn(double a, double reference) {
    return reference + halfTurnDiff(a, reference);
}

} // namespace waymark
