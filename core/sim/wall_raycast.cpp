#include "sim/wall_raycast.hpp"

#include <cmath>

namespace waymark {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

} // namespace

void castWallColumns(const std::vector<WallSegment>& walls, const Eigen::Vector2d& cam,
                     const Eigen::Vector2d& fwd, const Eigen::Vector2d& right, int width, double cx,
                     double fx, std::vector<ColumnHit>& hits) {
    hits.assign(size_t(std::max(width, 0)), ColumnHit{});
    for (int u = 0; u < width; ++u) {
        const Eigen::Vector2d d = fwd + ((u - cx) / fx) * right;
        ColumnHit best;
        for (size_t w = 0; w < walls.size(); ++w) {
            const Eigen::Vector2d e = walls[w].b - walls[w].a;
            const double den = cross2(d, e);
            if (std::abs(den) < 1e-12)
                continue;
            const Eigen::Vector2d ac = walls[w].a - cam;
            const double t = cross2(ac, e) / den; // depth: d has unit forward component
            const double s = cross2(ac, d) / den; // fraction along the wall
            if (t > 1e-4 && t < best.depth && s >= 0.0 && s <= 1.0)
                best = {int(w), t, s * e.norm()};
        }
        hits[size_t(u)] = best;
    }
}

} // namespace waymark
