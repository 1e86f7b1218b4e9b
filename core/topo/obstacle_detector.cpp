#include "topo/obstacle_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace waymark {

std::optional<ObstacleAhead> findObstacle(const DepthCurve& curve, const CorridorObservation& walls,
                                          const ObstacleParams& p, std::pair<int, int>* columns) {
    // The walls' frame: both walls, or one placed with the corridor's known width
    // (placeWithKnownWidth). With one wall alone the other's place is a guess, and a door or an
    // outlet could stand in the band.
    if (!walls.heading_error || !walls.lateral_offset || !std::isfinite(walls.half_width))
        return std::nullopt;
    const double hw = walls.half_width, off = *walls.lateral_offset;
    const auto rays = columnRayModel(curve);
    if (!rays)
        return std::nullopt;
    const int n = static_cast<int>(curve.valid.size());
    const double axis = *walls.heading_error;
    const AlignedCurve a = alignCurve(curve, axis);
    // Corridor frame, x to the right of the camera: the walls stand at xl and xr.
    const double xl = -(hw - off), xr = hw + off;
    const double lo = xl + p.wall_margin, hi = xr - p.wall_margin;
    if (hi - lo < 0.3)
        return std::nullopt;
    auto inBand = [&](int u) {
        const size_t i = static_cast<size_t>(u);
        // The margin grows with distance: a heading error of a few degrees moves far wall
        // points inward.
        const double m = p.margin_per_m * a.z[i];
        return curve.valid[i] && a.z[i] > 0.3 && a.z[i] < p.look_ahead && a.x[i] > lo + m &&
               a.x[i] < hi - m;
    };
    // The corridor beyond z: a column whose ray is still between the walls there and that sees
    // farther, or nothing at all (beyond the sensor's range).
    const double c = std::cos(axis), s = std::sin(axis);
    auto seesBeyond = [&](int u, double z) {
        const size_t i = static_cast<size_t>(u);
        const double slope = rays->second + rays->first * u; // x/z in the camera frame
        const double dz = c + slope * s, dx = -s + slope * c;
        if (dz <= 0.0)
            return false;
        const double x = dx * z / dz;
        if (x <= lo || x >= hi)
            return false;
        return !curve.measured[i] ? !curve.valid[i] || a.z[i] > z : a.z[i] > z;
    };

    std::optional<ObstacleAhead> best;
    for (int u = 0; u < n;) {
        if (!inBand(u)) {
            ++u;
            continue;
        }
        int end = u + 1; // one surface: no depth step between neighbours
        while (end < n && inBand(end) &&
               std::abs(a.z[static_cast<size_t>(end)] - a.z[static_cast<size_t>(end - 1)]) < 0.3)
            ++end;
        if (end - u >= p.min_columns) {
            // The band only seeds the run: the object's surface may reach nearer the walls.
            auto sameSurface = [&](int k, int next) {
                const size_t i = static_cast<size_t>(next), j = static_cast<size_t>(k);
                return curve.valid[i] && std::abs(a.z[i] - a.z[j]) < 0.3 && a.x[i] > xl + 0.05 &&
                       a.x[i] < xr - 0.05;
            };
            while (u > 0 && sameSurface(u, u - 1))
                --u;
            while (end < n && sameSurface(end - 1, end))
                ++end;
            double zmin = std::numeric_limits<double>::infinity(), zmax = 0.0;
            double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
            for (int k = u; k < end; ++k) {
                const size_t i = static_cast<size_t>(k);
                zmin = std::min(zmin, a.z[i]);
                zmax = std::max(zmax, a.z[i]);
                xmin = std::min(xmin, a.x[i]);
                xmax = std::max(xmax, a.x[i]);
            }
            int run = 0, longest = 0; // the widest view past it between the walls
            for (int k = 0; k < n; ++k) {
                run = (k < u || k >= end) && seesBeyond(k, zmax + p.behind) ? run + 1 : 0;
                longest = std::max(longest, run);
            }
            if (longest >= 6 && xmax - xmin >= 0.1 && (!best || zmin < best->distance)) {
                ObstacleAhead o;
                o.distance = zmin;
                o.depth_seen = zmax - zmin;
                o.left = off - xmin; // + left of the centre line
                o.right = off - xmax;
                const double leftGap = hw - o.left, rightGap = o.right + hw;
                const double need = p.robot_width + 2.0 * p.clearance;
                o.passable = std::max(leftGap, rightGap) >= need;
                o.half_width = hw;
                o.camera_lateral = off;
                o.pass_lateral = leftGap >= rightGap ? 0.5 * (hw + o.left) : 0.5 * (o.right - hw);
                best = o;
                if (columns)
                    *columns = {u, end - 1};
            }
        }
        u = end;
    }
    return best;
}

void maskColumns(DepthCurve& curve, int first, int last) {
    const int n = static_cast<int>(curve.valid.size());
    while (first > 0 && curve.valid[static_cast<size_t>(first - 1)] &&
           !curve.measured[static_cast<size_t>(first - 1)])
        --first;
    while (last + 1 < n && curve.valid[static_cast<size_t>(last + 1)] &&
           !curve.measured[static_cast<size_t>(last + 1)])
        ++last;
    for (int u = std::max(first, 0); u <= std::min(last, n - 1); ++u) {
        const size_t i = static_cast<size_t>(u);
        curve.valid[i] = curve.measured[i] = 0;
        curve.x[i] = curve.z[i] = 0.0;
    }
}

} // namespace waymark
