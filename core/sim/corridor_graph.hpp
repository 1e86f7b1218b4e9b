#pragma once

#include "sim/world.hpp"

#include <set>
#include <string>
#include <vector>

namespace waymark {

// Returns the nodes of a shortest corridor path from `from` to `to` (both included), or an
// empty vector when no corridor joins them.
std::vector<std::string> shortestCorridorPath(const World& world, const std::string& from,
                                              const std::string& to);

// Returns the walk that visits `stops` in order, each consecutive pair joined by its shortest
// corridor path. Throws std::invalid_argument naming the pair that no corridor joins.
std::vector<std::string> expandWalk(const World& world, const std::vector<std::string>& stops);

// Returns the length of the corridor edge between two nodes, or a negative value when none.
double edgeLength(const World& world, const std::string& a, const std::string& b);

// Returns the nodes the simulated operator labels while learning: with mark_crossings, every
// node of degree >= 3 or visited more than once by the walk.
std::set<std::string> crossingNodes(const World& world, const std::vector<std::string>& walk);

} // namespace waymark
