#include "topo/corridor_features.hpp"

#include "topo/obstacle_detector.hpp"

#include <algorithm>
#include <cmath>

namespace waymark {
namespace {

constexpr int kNoSpan = 2; // label of a column outside every span

// One side of the curve, ordered from the image edge inward and mirrored for the right side so
// that its wall lies at negative x and an outlet reads (0, -1, 1) as on the left (reversing the
// order and negating x leaves every slope's sign as it was).
struct SideView {
    std::vector<double> z, x;
    std::vector<char> ok;       // valid and within range
    std::vector<char> measured; // not filled in
    std::vector<int> label;
    std::vector<double> ray_dz, ray_dx; // each column's ray direction in this frame
};

struct SideAnalysis {
    std::optional<double> level;                // the wall line's x (negative), m
    std::vector<double> wall_z;                 // z of the points seen on it, ascending
    std::optional<OutletPattern> nearest, wide; // the nearest pattern; the nearest wide outlet
    double z_fov = std::numeric_limits<double>::infinity(); // where the wall enters the view
};

SideView sideView(const AlignedCurve& a, const std::vector<char>& ok,
                  const std::vector<char>& measured, const std::vector<int>& label,
                  const std::vector<double>& rayDz, const std::vector<double>& rayDx, bool right) {
    SideView v{a.z, a.x, ok, measured, label, rayDz, rayDx};
    if (right) {
        std::reverse(v.measured.begin(), v.measured.end());
        std::reverse(v.z.begin(), v.z.end());
        std::reverse(v.x.begin(), v.x.end());
        std::reverse(v.ok.begin(), v.ok.end());
        std::reverse(v.label.begin(), v.label.end());
        std::reverse(v.ray_dz.begin(), v.ray_dz.end());
        std::reverse(v.ray_dx.begin(), v.ray_dx.end());
        for (double& x : v.x)
            x = -x;
        for (double& x : v.ray_dx)
            x = -x;
    }
    return v;
}

// Where column i's ray meets the wall line x = level (infinity when it runs away from it).
double rayHitsWall(const SideView& v, int i, double level) {
    const double dx = v.ray_dx[static_cast<size_t>(i)];
    return dx < 0.0 ? level / dx * v.ray_dz[static_cast<size_t>(i)]
                    : std::numeric_limits<double>::infinity();
}

double median(std::vector<double> v) {
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

// The wall's level: the Flat runs beside the robot grouped by level, the group with the most
// wall length along z winning (a door's back or a box is shorter than the wall it is in).
std::optional<double> wallLevel(const SideView& v, const FeatureThresholds& th) {
    struct Run {
        double level, extent;
    };
    std::vector<Run> runs;
    const int n = static_cast<int>(v.z.size());
    for (int i = 0; i < n;) {
        if (!v.ok[static_cast<size_t>(i)] || v.label[static_cast<size_t>(i)] != 0) {
            ++i;
            continue;
        }
        int end = i;
        std::vector<double> xs;
        double zmin = v.z[static_cast<size_t>(i)], zmax = zmin;
        while (end < n && v.ok[static_cast<size_t>(end)] &&
               v.label[static_cast<size_t>(end)] == 0) {
            xs.push_back(v.x[static_cast<size_t>(end)]);
            zmin = std::min(zmin, v.z[static_cast<size_t>(end)]);
            zmax = std::max(zmax, v.z[static_cast<size_t>(end)]);
            ++end;
        }
        const double level = median(xs);
        if (level < -0.2) // a wall, not something straight ahead
            runs.push_back({level, zmax - zmin});
        i = end;
    }
    double bestSupport = 0.0, bestLevel = 0.0;
    for (const Run& r : runs) {
        double support = 0.0, weighted = 0.0;
        for (const Run& o : runs) {
            if (std::abs(o.level - r.level) <= th.wall_tolerance) {
                support += o.extent;
                weighted += o.extent * o.level;
            }
        }
        if (support > bestSupport + 1e-9 ||
            (std::abs(support - bestSupport) <= 1e-9 && r.level > bestLevel)) {
            bestSupport = support;
            bestLevel = support > 0.0 ? weighted / support : r.level;
        }
    }
    if (bestSupport < th.min_wall_support)
        return std::nullopt;
    return bestLevel;
}

// Finds the outlet-like patterns beside the wall: a run of points behind the wall line that
// leaves a Flat stretch of the wall at its near edge (z_near) and comes back to the wall line at
// its far side (z_far) through a Rising part, never closing inside a gap; the width is the
// narrowest the measurements allow, so that dropouts cannot widen a door into an outlet.
void findPatterns(const SideView& v, double level, double highWidth, const FeatureThresholds& th,
                  SideAnalysis& out) {
    const int n = static_cast<int>(v.z.size());
    const double tol = th.wall_tolerance;
    auto behind = [&](int i) {
        return v.ok[static_cast<size_t>(i)] && v.x[static_cast<size_t>(i)] < level - tol;
    };
    auto back = [&](int i) {
        return v.ok[static_cast<size_t>(i)] && v.x[static_cast<size_t>(i)] >= level - tol;
    };
    for (int i = 0; i < n;) {
        if (!behind(i)) {
            ++i;
            continue;
        }
        int k = i;
        double xmin = v.x[static_cast<size_t>(i)];
        while (k < n && !back(k)) {
            if (v.ok[static_cast<size_t>(k)])
                xmin = std::min(xmin, v.x[static_cast<size_t>(k)]);
            ++k;
        }
        const int start = i;
        i = k;
        if (k >= n || !v.ok[static_cast<size_t>(k - 1)])
            continue; // never seen to close, or closing inside a gap
        // Near edge: back over the transition (at the wall's level, sloping) to the wall's Flat.
        int j = start - 1;
        bool clean = true;
        while (j >= 0 && start - j <= 40) {
            const size_t s = static_cast<size_t>(j);
            if (!v.ok[s] || std::abs(v.x[s] - level) > tol) {
                clean = false;
                break;
            }
            if (v.label[s] == 0)
                break;
            --j;
        }
        if (clean && j < 0) {
            // The near edge is outside the view (the robot is close to the opening): its width
            // is at least what lies between where the view's edge meets the wall line and the
            // far side. Only a width that is surely wide counts; a narrow one stays unknown.
            bool rises = false;
            for (int c = start; c <= k && !rises; ++c)
                rises = v.label[static_cast<size_t>(c)] == 1;
            const double zEdge = rayHitsWall(v, 0, level);
            const OutletPattern p{zEdge, v.z[static_cast<size_t>(k)], level - xmin};
            if (rises && p.depth >= th.min_outlet_depth && p.width() >= highWidth) {
                if (!out.nearest)
                    out.nearest = p;
                if (!out.wide)
                    out.wide = p;
            }
            continue;
        }
        if (!clean || j < 0 || start - j > 40)
            continue;
        // The pattern (0, -1, 1): leaving the wall line backwards is the falling part (an
        // occlusion edge, along a ray: Falling, or Flat for a far one), then a Rising part, the
        // opening's far side, must bring it back.
        bool rising = false;
        for (int c = start; c <= k && !rising; ++c)
            rising = v.label[static_cast<size_t>(c)] == 1;
        // The edge B: where the last column still on the wall line looks at it. Its ray is
        // exact where the smoothed depth of an occlusion edge is not.
        int edge = j;
        for (int m = j; m < start; ++m)
            if (v.x[static_cast<size_t>(m)] >= level - th.wall_tolerance / 3.0)
                edge = m;
        // Columns filled in after it may have been wall as well: the narrowest pattern the
        // measurements allow (a door must never grow into an outlet through a dropout).
        while (edge + 1 < k && !v.measured[static_cast<size_t>(edge + 1)])
            ++edge;
        // B lies between where the last wall column's ray and the next one's meet the wall line:
        // take the far bound, for the same reason.
        const double zNear =
            std::min(rayHitsWall(v, std::min(edge + 1, k), level), v.z[static_cast<size_t>(k)]);
        const OutletPattern p{zNear, v.z[static_cast<size_t>(k)], level - xmin};
        if (!rising || p.width() <= 0.0 || p.depth < th.min_outlet_depth)
            continue;
        if (!out.nearest)
            out.nearest = p;
        if (!out.wide && p.width() >= highWidth)
            out.wide = p;
    }
}

SideAnalysis analyseSide(const SideView& v, double highWidth, const FeatureThresholds& th) {
    SideAnalysis out;
    out.level = wallLevel(v, th);
    if (!out.level)
        return out;
    const double level = *out.level;
    // On the wall: Flat, near its line, and where the column's ray meets the line to within the
    // depth tolerance. The last test matters on grazing rays, where a point far behind the
    // wall's end (through an opening) is still within wall_tolerance of the line.
    for (size_t i = 0; i < v.z.size(); ++i) {
        if (!v.ok[i] || v.label[i] != 0 || std::abs(v.x[i] - level) > th.wall_tolerance)
            continue;
        const double hit = rayHitsWall(v, static_cast<int>(i), level);
        if (std::abs(v.z[i] - hit) <= th.wall_depth_tolerance * hit + 0.05)
            out.wall_z.push_back(v.z[i]);
    }
    std::sort(out.wall_z.begin(), out.wall_z.end());
    if (!v.z.empty())
        out.z_fov = rayHitsWall(v, 0, level);
    findPatterns(v, level, highWidth, th, out);
    return out;
}

// True when the wall is seen over [za, zb] without a gap of `maxGap` or more.
bool covered(const SideAnalysis& s, double za, double zb, double maxGap) {
    if (!s.level || !(zb > za))
        return false;
    double prev = za;
    for (double z : s.wall_z) {
        if (z <= za)
            continue;
        if (z >= zb)
            break;
        if (z - prev >= maxGap)
            return false;
        prev = z;
    }
    return zb - prev < maxGap;
}

bool overlaps(const OutletPattern& a, const OutletPattern& b) {
    return a.z_near < b.z_far && b.z_near < a.z_far;
}

// The corridor axis from the Flat spans' own directions (least-squares lines, weighted by their
// columns): a refinement of the segmentation's axis that needs no parameters of it.
std::optional<double> axisFromSpans(const DepthCurve& curve, const std::vector<CurveSpan>& spans) {
    double sum = 0.0, weight = 0.0;
    for (const CurveSpan& s : spans) {
        if (s.slope != Slope::Flat || s.last - s.first + 1 < 8)
            continue;
        double mz = 0, mx = 0;
        const int m = s.last - s.first + 1;
        for (int u = s.first; u <= s.last; ++u) {
            mz += curve.z[static_cast<size_t>(u)];
            mx += curve.x[static_cast<size_t>(u)];
        }
        mz /= m;
        mx /= m;
        double szz = 0, szx = 0;
        for (int u = s.first; u <= s.last; ++u) {
            const double dz = curve.z[static_cast<size_t>(u)] - mz;
            szz += dz * dz;
            szx += dz * (curve.x[static_cast<size_t>(u)] - mx);
        }
        if (szz < 0.04 * m) // under ~0.2 m deep along z: no direction to speak of
            continue;
        sum += m * std::atan(szx / szz);
        weight += m;
    }
    if (weight <= 0.0)
        return std::nullopt;
    return sum / weight;
}

} // namespace

CorridorObservation extractFeatures(const DepthCurve& curve, const std::vector<CurveSpan>& spans,
                                    const FeatureThresholds& th, double maxRange,
                                    double knownHalfWidth) {
    CorridorObservation obs;
    const int n = static_cast<int>(curve.valid.size());
    const auto rays = columnRayModel(curve);
    if (!rays || n == 0)
        return obs;
    // Without a wall the axis is taken as the optical axis, for the front wall alone.
    const double axis = axisFromSpans(curve, spans).value_or(0.0);

    const AlignedCurve a = alignCurve(curve, axis);
    std::vector<char> ok(static_cast<size_t>(n), 0);
    std::vector<int> label(static_cast<size_t>(n), kNoSpan);
    for (int u = 0; u < n; ++u)
        ok[static_cast<size_t>(u)] =
            curve.valid[static_cast<size_t>(u)] && curve.z[static_cast<size_t>(u)] <= maxRange;
    for (const CurveSpan& s : spans)
        for (int u = std::max(s.first, 0); u <= std::min(s.last, n - 1); ++u)
            label[static_cast<size_t>(u)] = static_cast<int>(s.slope);

    std::vector<double> rayDz(static_cast<size_t>(n)), rayDx(static_cast<size_t>(n));
    for (int u = 0; u < n; ++u) { // each column's ray direction (dz, dx) in the corridor frame
        const double s = rays->second + rays->first * u;
        rayDz[static_cast<size_t>(u)] = std::cos(axis) + s * std::sin(axis);
        rayDx[static_cast<size_t>(u)] = -std::sin(axis) + s * std::cos(axis);
    }
    const SideAnalysis left =
        analyseSide(sideView(a, ok, curve.measured, label, rayDz, rayDx, false), th.left_high, th);
    const SideAnalysis right =
        analyseSide(sideView(a, ok, curve.measured, label, rayDz, rayDx, true), th.right_high, th);
    const bool walls = left.level || right.level;

    // Side walls, in the corridor frame (x right positive).
    const bool hasL = left.level.has_value(), hasR = right.level.has_value();
    const double xl = hasL ? *left.level : 0.0, xr = hasR ? -*right.level : 0.0;
    if (hasL)
        obs.left_wall = -xl;
    if (hasR)
        obs.right_wall = xr;
    if (hasL && hasR) {
        obs.half_width = 0.5 * (xr - xl);
        obs.lateral_offset = 0.5 * (xl + xr);
    } else if (walls && std::isfinite(knownHalfWidth)) {
        placeWithKnownWidth(obs, knownHalfWidth);
    } else if (walls) {
        obs.half_width = hasL ? -xl : xr; // as eq. 6 does: assume the robot on the centre line
    }
    if (walls) {
        obs.heading_error = axis;
        obs.left = left.nearest;
        obs.right = right.nearest;
    }

    // The front wall: a Rising (across the axis) surface between the side walls (without walls:
    // straight ahead of the camera).
    constexpr double kAhead = 0.3;
    const double off = obs.lateral_offset.value_or(0.0); // the unseen wall: where it must be
    const double lo = walls ? (hasL ? xl : -(obs.half_width - off)) + th.wall_tolerance : -kAhead;
    const double hi = walls ? (hasR ? xr : obs.half_width + off) - th.wall_tolerance : kAhead;
    std::vector<double> frontZ;
    double far = 0.0;
    for (int u = 0; u < n; ++u) {
        const size_t i = static_cast<size_t>(u);
        if (!ok[i])
            continue;
        far = std::max(far, a.z[i]);
        if (label[i] == 1 && a.x[i] > lo && a.x[i] < hi)
            frontZ.push_back(a.z[i]);
    }
    if (frontZ.size() >= 3)
        obs.front_distance = median(frontZ);
    const std::optional<double>& df = obs.front_distance;
    const double farEnough = 0.85 * maxRange; // the sensor's reach: a continuing corridor
    int& fl = obs.features[0];
    int& ff = obs.features[1];
    int& fr = obs.features[2];

    if (!walls) { // only a wall right ahead is confident: the robot cannot go on
        ff = df && *df < th.front_low1 ? 0 : -1;
        return obs;
    }

    std::optional<OutletPattern> junction = left.wide;
    if (right.wide && (!junction || right.wide->z_near < junction->z_near))
        junction = right.wide;

    if (junction) {
        const double za = junction->z_near, zb = junction->z_far;
        fl = left.wide && overlaps(*left.wide, *junction) ? 1
             : covered(left, za, zb, th.left_low)         ? 0
                                                          : -1;
        fr = right.wide && overlaps(*right.wide, *junction) ? 1
             : covered(right, za, zb, th.right_low)         ? 0
                                                            : -1;
        if (df) {
            const double beyond = *df - zb;
            ff = beyond > th.front_high2 ? 1 : beyond < th.front_low2 ? 0 : -1;
        } else {
            ff = far >= std::min(zb + th.front_high2, farEnough) ? 1 : -1;
        }
        obs.junction_distance = 0.5 * (za + zb);
        return obs;
    }

    // No side outlet: the walls up to the front wall decide the sides, or, with none, up to an
    // outlet's width past omega_f^H1, so that a junction straddling omega_f^H1 shows as a gap.
    const double zEnd = df ? *df : th.front_high1 + std::max(th.left_high, th.right_high);
    fl = covered(left, left.z_fov, zEnd, th.left_low) ? 0 : -1;
    fr = covered(right, right.z_fov, zEnd, th.right_low) ? 0 : -1;
    if (df) {
        // The front wall is a dead end's only when no opening is seen beside the walls up to it:
        // an unrecognised side outlet next to a far front wall would otherwise read as a
        // corridor going on. (Without a front wall in range the corridor goes on anyway.)
        const bool closed = covered(left, left.z_fov, *df, th.left_low) &&
                            covered(right, right.z_fov, *df, th.right_low);
        ff = *df < th.front_low1 ? 0 : (*df > th.front_high1 && closed) ? 1 : -1;
        if (*df < 2.0 * th.front_low1)
            obs.junction_distance = *df - obs.half_width; // a dead end's turning point
    } else {
        ff = far >= std::min(th.front_high1, farEnough) ? 1 : -1;
    }
    return obs;
}

void placeWithKnownWidth(CorridorObservation& obs, double knownHalfWidth) {
    if (!std::isfinite(knownHalfWidth) || obs.left_wall.has_value() == obs.right_wall.has_value())
        return;
    obs.half_width = knownHalfWidth;
    obs.lateral_offset =
        obs.left_wall ? knownHalfWidth - *obs.left_wall : *obs.right_wall - knownHalfWidth;
}

CorridorObservation observeCorridor(const DepthFrame& frame, const ObservationParams& params) {
    DepthCurve curve = extractDepthCurve(frame, params.curve);
    const double known = params.corridor_half_width;
    const CorridorObservation first =
        extractFeatures(curve, segmentCurve(curve, params.segmentation), params.thresholds,
                        params.max_range, known);
    std::pair<int, int> columns;
    const auto obstacle = findObstacle(curve, first, params.obstacle, &columns);
    if (!obstacle || !obstacle->passable)
        return first; // none, or one that closes the corridor as a wall would
    maskColumns(curve, columns.first, columns.second);
    CorridorObservation obs = extractFeatures(curve, segmentCurve(curve, params.segmentation),
                                              params.thresholds, params.max_range, known);
    if (!obs.heading_error) { // the object hid the walls' frame: keep the one it was seen in
        obs.heading_error = first.heading_error;
        obs.lateral_offset = first.lateral_offset;
        obs.half_width = first.half_width;
        obs.left_wall = first.left_wall;
        obs.right_wall = first.right_wall;
    }
    obs.obstacle = obstacle;
    return obs;
}

} // namespace waymark
