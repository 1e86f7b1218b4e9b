#pragma once

#include "lights/least_squares_user_map.hpp"
#include "lights/loop_closing.hpp"

namespace waymark {

// The method a new user map is made with when nobody chooses: least squares measured better
// than eq. 1-2 on every lights sample at 1 % odometry noise (docs/formats.md, issue 10's note).
inline constexpr UserMapMethod kDefaultUserMapMethod = UserMapMethod::LeastSquares;

// Returns the user map of `pairs` made with `method`: eq. 1-2 closes the cycles and merges the
// records (closeLoops); least squares then re-estimates its geometry. Throws as closeLoops.
inline UserMap buildUserMap(const RobotMap& robot, const std::vector<CyclePair>& pairs,
                            UserMapMethod method = kDefaultUserMapMethod) {
    UserMap closed = closeLoops(robot, pairs);
    return method == UserMapMethod::Paper ? closed : leastSquaresUserMap(robot, closed);
}

} // namespace waymark
