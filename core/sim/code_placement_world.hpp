#pragma once

#include "markers/code_placement.hpp"
#include "sim/world.hpp"

#include <string>
#include <vector>

namespace waymark {

// A world's building outline as code placement sees it: the walls that block sight and the
// places a robot reaches from the world's nodes.
struct PlacementSite {
    std::vector<PlacementWall> walls;
    std::vector<Eigen::Vector2d> places;
};

// Returns the site of `world`: worldWalls, and the reachable places (a `step` grid, a robot of
// radius `clearance`) from every corridor node and corridor middle. Throws std::invalid_argument
// when the world has no node or none of them stands in free space.
PlacementSite placementSiteFor(const World& world, double step = 0.25, double clearance = 0.25);

// Returns the codes of `world` as placed codes (for coverage of an existing layout).
std::vector<PlacedCode> placedCodesOf(const World& world);

// Returns label n (0-based) of a plan: "A01" .. "A99", "B01" .. (three characters, which fit
// the paper's 10x10 symbol), starting at letter `first`.
std::string placementLabel(int n, char first = 'A');

// Returns `world` with its codes replaced by `codes`, labelled `labels` (same order and count),
// side `size_m`, centre `height_m` above the floor.
World worldWithPlacedCodes(const World& world, const std::vector<PlacedCode>& codes,
                           const std::vector<std::string>& labels, double size_m,
                           double height_m = 0.55);

} // namespace waymark
