#include "sim/corridor_walls.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace waymark {
namespace {

using Quad = std::array<Eigen::Vector2d, 4>; // counter-clockwise

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

// The parameter interval of a->b strictly inside the convex counter-clockwise quad, or an
// empty interval (lo >= hi). Cyrus-Beck clipping against each edge's inner half-plane.
void insideInterval(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Quad& q, double& lo,
                    double& hi) {
    lo = 0.0;
    hi = 1.0;
    const Eigen::Vector2d d = b - a;
    constexpr double kEps = 1e-7; // points on the boundary count as outside
    for (size_t i = 0; i < 4; ++i) {
        const Eigen::Vector2d e = q[(i + 1) % 4] - q[i];
        // Inside when cross(e, p - q[i]) > 0.
        const double f0 = cross(e, a - q[i]) - kEps * e.norm();
        const double fd = cross(e, d);
        if (std::abs(fd) < 1e-15) {
            if (f0 <= 0) {
                lo = 1.0;
                hi = 0.0;
                return;
            }
            continue;
        }
        const double t = -f0 / fd;
        if (fd > 0)
            lo = std::max(lo, t);
        else
            hi = std::min(hi, t);
        if (lo >= hi)
            return;
    }
}

// The parameter interval of a->b that lies on a side of `q` running along it: walls two
// rectangles share. Facing the same way (interiors on one side) it is one wall, kept on the
// earlier rectangle (`drop_same` true for the later one); facing opposite ways the rectangles
// touch and it is no wall at all.
void sharedInterval(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Quad& q,
                    bool drop_same, std::vector<std::pair<double, double>>& cuts) {
    const Eigen::Vector2d d = b - a;
    const double len2 = d.squaredNorm();
    for (size_t i = 0; i < 4; ++i) {
        const Eigen::Vector2d p = q[i], e = q[(i + 1) % 4] - q[i];
        const double el = e.norm();
        if (el < 1e-12 || std::abs(cross(d, e)) > 1e-9 * std::sqrt(len2) * el ||
            std::abs(cross(d, p - a)) > 1e-9 * std::sqrt(len2))
            continue;
        const bool same = d.dot(e) > 0;
        if (same && !drop_same)
            continue;
        double t0 = (p - a).dot(d) / len2, t1 = (p + e - a).dot(d) / len2;
        if (t0 > t1)
            std::swap(t0, t1);
        t0 = std::max(t0, 0.0);
        t1 = std::min(t1, 1.0);
        if (t0 < t1)
            cuts.emplace_back(t0, t1);
    }
}

} // namespace

std::vector<WallSegment> corridorWalls(const World& world) {
    const double h = 0.5 * world.corridor_width;
    std::vector<Quad> quads;
    for (const auto& e : world.edges) {
        const auto ia = world.nodes.find(e.from), ib = world.nodes.find(e.to);
        if (ia == world.nodes.end() || ib == world.nodes.end())
            continue;
        const Eigen::Vector2d a = ia->second, b = ib->second;
        if ((b - a).norm() < 1e-9)
            continue;
        const Eigen::Vector2d u = (b - a).normalized(), n(-u.y(), u.x());
        const Eigen::Vector2d a0 = a - h * u, b0 = b + h * u;
        quads.push_back({a0 - h * n, b0 - h * n, b0 + h * n, a0 + h * n});
    }
    // An open door is one more rectangle on the corridor's side: the union opens the wall there
    // and walls the recess.
    for (const WorldDoor& d : world.doors) {
        const auto ia = world.nodes.find(d.from), ib = world.nodes.find(d.to);
        if (ia == world.nodes.end() || ib == world.nodes.end())
            continue;
        const Eigen::Vector2d u = (ib->second - ia->second).normalized();
        const Eigen::Vector2d n = (d.left ? 1.0 : -1.0) * Eigen::Vector2d(-u.y(), u.x());
        const Eigen::Vector2d mid = ia->second + d.at * u + h * n;
        const Eigen::Vector2d p0 = mid - 0.5 * d.width * u, p1 = mid + 0.5 * d.width * u;
        const Eigen::Vector2d q0 = p0 + d.depth * n, q1 = p1 + d.depth * n;
        if (d.left)
            quads.push_back({p0, p1, q1, q0});
        else
            quads.push_back({p1, p0, q0, q1});
    }
    std::vector<WallSegment> out;
    for (size_t qi = 0; qi < quads.size(); ++qi)
        for (size_t s = 0; s < 4; ++s) {
            const Eigen::Vector2d a = quads[qi][s], b = quads[qi][(s + 1) % 4];
            // Pieces of this side outside every other rectangle.
            std::vector<std::pair<double, double>> cuts;
            for (size_t qj = 0; qj < quads.size(); ++qj) {
                if (qj == qi)
                    continue;
                double lo = 0, hi = 0;
                insideInterval(a, b, quads[qj], lo, hi);
                if (lo < hi)
                    cuts.emplace_back(lo, hi);
                sharedInterval(a, b, quads[qj], qj < qi, cuts);
            }
            std::sort(cuts.begin(), cuts.end());
            double t = 0.0;
            const double len = (b - a).norm();
            auto emit = [&](double t0, double t1) {
                if ((t1 - t0) * len > 1e-6)
                    out.push_back({a + t0 * (b - a), a + t1 * (b - a)});
            };
            for (const auto& [lo, hi] : cuts) {
                if (lo > t)
                    emit(t, lo);
                t = std::max(t, hi);
            }
            emit(t, 1.0);
        }
    return out;
}

std::vector<WallSegment> worldWalls(const World& world) {
    std::vector<WallSegment> out = corridorWalls(world);
    for (const auto& line : world.walls)
        for (size_t i = 0; i + 1 < line.size(); ++i)
            out.push_back({line[i], line[i + 1]});
    for (const WorldObstacle& o : world.obstacles) {
        const Eigen::Vector2d c(o.x, o.y), hx(0.5 * o.width, 0), hy(0, 0.5 * o.depth);
        const Eigen::Vector2d p[4] = {c - hx - hy, c + hx - hy, c + hx + hy, c - hx + hy};
        for (int i = 0; i < 4; ++i)
            out.push_back({p[i], p[(i + 1) % 4]});
    }
    return out;
}

} // namespace waymark
