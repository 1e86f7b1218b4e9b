#pragma once

#include "sim/corridor_walls.hpp"

#include <Eigen/Core>

#include <vector>

namespace waymark {

// Where one image column's ray meets the nearest wall: the wall's index, the depth along the
// optical axis and the distance from the wall's first end; wall -1 when nothing is hit.
struct ColumnHit {
    int wall = -1;
    double depth = 1e9;
    double s = 0.0;
};

// Casts one horizontal ray per image column from `cam` (a pinhole camera looking along unit
// `fwd`, `right` its unit right) at the walls: column u looks along fwd + (u - cx)/fx * right.
// Fills `hits` with one entry per column (`width` of them).
void castWallColumns(const std::vector<WallSegment>& walls, const Eigen::Vector2d& cam,
                     const Eigen::Vector2d& fwd, const Eigen::Vector2d& right, int width, double cx,
                     double fx, std::vector<ColumnHit>& hits);

} // namespace waymark
