#include "sim/code_placement_world.hpp"

#include "sim/corridor_walls.hpp"

#include <cstdio>
#include <stdexcept>

namespace waymark {
namespace {

std::string formatMetres(double m) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", m);
    return buf;
}

} // namespace

PlacementSite placementSiteFor(const World& world, double step, double clearance) {
    PlacementSite site;
    for (const auto& w : worldWalls(world))
        site.walls.push_back({w.a, w.b});
    std::vector<Eigen::Vector2d> seeds;
    for (const auto& name : world.node_order)
        seeds.push_back(world.nodes.at(name));
    // A corridor's middle is inside it even where its end nodes sit on end walls.
    for (const auto& e : world.edges)
        seeds.push_back((world.nodes.at(e.from) + world.nodes.at(e.to)) / 2.0);
    if (seeds.empty())
        throw std::invalid_argument(
            "world \"" + world.name +
            "\" has no corridor node: code placement starts from the nodes");
    site.places = reachablePlaces(site.walls, seeds, step, clearance);
    if (site.places.empty())
        throw std::invalid_argument("world \"" + world.name +
                                    "\": no node nor corridor middle stands in free space (" +
                                    formatMetres(clearance) + " m from every wall)");
    return site;
}

std::vector<PlacedCode> placedCodesOf(const World& world) {
    std::vector<PlacedCode> out;
    for (const auto& c : world.codes)
        out.push_back({Eigen::Vector2d(c.x, c.y), c.yaw});
    return out;
}

std::string placementLabel(int n, char first) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%c%02d", char(first + n / 99), n % 99 + 1);
    return buf;
}

World worldWithPlacedCodes(const World& world, const std::vector<PlacedCode>& codes,
                           const std::vector<std::string>& labels, double size_m, double height_m) {
    World out = world;
    out.codes.clear();
    for (size_t i = 0; i < codes.size(); ++i) {
        WorldCode c;
        c.label = labels.at(i);
        c.x = codes[i].position.x();
        c.y = codes[i].position.y();
        c.z = height_m;
        c.yaw = codes[i].yaw;
        c.size = size_m;
        out.codes.push_back(c);
    }
    return out;
}

} // namespace waymark
