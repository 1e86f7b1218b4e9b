#pragma once

#include "geometry/pose2.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <optional>
#include <vector>

namespace waymark {

// Returns the rigid transform taking `from[i]` onto `to[i]` in the least-squares sense
// (Umeyama, no scale), when two of `to` are at least `min_spread_m` apart (closer points leave
// the angle to their noise); nothing otherwise or when the sizes differ.
inline std::optional<Pose2> rigidFit(const std::vector<Eigen::Vector2d>& from,
                                     const std::vector<Eigen::Vector2d>& to, double min_spread_m) {
    if (from.size() != to.size() || to.size() < 2)
        return std::nullopt;
    double spread = 0.0;
    for (size_t i = 0; i < to.size(); ++i)
        for (size_t j = i + 1; j < to.size(); ++j)
            spread = std::max(spread, (to[i] - to[j]).norm());
    if (spread < min_spread_m)
        return std::nullopt;
    Eigen::Matrix2Xd src(2, long(from.size())), dst(2, long(to.size()));
    for (size_t i = 0; i < to.size(); ++i) {
        src.col(long(i)) = from[i];
        dst.col(long(i)) = to[i];
    }
    const Eigen::Matrix3d t = Eigen::umeyama(src, dst, false);
    return Pose2(Eigen::Vector2d(t.topRightCorner<2, 1>()), std::atan2(t(1, 0), t(0, 0)));
}

} // namespace waymark
