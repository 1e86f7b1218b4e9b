#pragma once

#include "sim/world.hpp"

#include <Eigen/Core>

#include <vector>

namespace waymark {

// One straight piece of wall in the world plane (metres).
struct WallSegment {
    Eigen::Vector2d a, b;
};

// Returns the walls of the corridors (DESIGN.md §3: centre lines of `corridor_width`): the
// boundary of the union of one rectangle per edge, each extended by half the width past both
// nodes so that corners close and dead ends get an end wall; junctions stay open. An open door
// adds its recess to the union.
std::vector<WallSegment> corridorWalls(const World& world);

// Returns every wall that blocks sight: corridorWalls, the world's `walls` polylines and the
// sides of its obstacles.
std::vector<WallSegment> worldWalls(const World& world);

} // namespace waymark
