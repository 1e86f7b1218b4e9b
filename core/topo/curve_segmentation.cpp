#include "topo/curve_segmentation.hpp"

#include "geometry/angles.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace waymark {
namespace {

// A run of valid columns [first, end).
struct Run {
    int first, end;
};

// True when the depth steps by more than `jump` (relative) from column u to u + 1: an occlusion
// edge, where the curve jumps along a ray instead of following a surface.
bool isJump(const DepthCurve& curve, int u, double jump) {
    const double a = curve.z[static_cast<size_t>(u)], b = curve.z[static_cast<size_t>(u + 1)];
    return std::max(a, b) > (1.0 + jump) * std::min(a, b);
}

// The runs of valid columns, cut at occlusion edges: each run follows one surface.
std::vector<Run> surfaceRuns(const DepthCurve& curve, double jump) {
    std::vector<Run> runs;
    const int n = static_cast<int>(curve.valid.size());
    for (int u = 0; u < n;) {
        if (!curve.valid[static_cast<size_t>(u)]) {
            ++u;
            continue;
        }
        int end = u + 1;
        while (end < n && curve.valid[static_cast<size_t>(end)] && !isJump(curve, end - 1, jump))
            ++end;
        runs.push_back({u, end});
        u = end;
    }
    return runs;
}

// The chord (dz, dx) around column u within its run: widened until it is min_chord long, so that
// the direction rides over noise on near surfaces, where neighbouring points are mm apart.
std::array<double, 2> tangent(const std::vector<double>& z, const std::vector<double>& x,
                              const Run& run, int u, const SegmentationParams& p) {
    std::array<double, 2> t{0.0, 0.0};
    for (int h = 1; h <= std::max(1, p.max_half_window); ++h) {
        const int lo = std::max(run.first, u - h), hi = std::min(run.end - 1, u + h);
        t = {z[static_cast<size_t>(hi)] - z[static_cast<size_t>(lo)],
             x[static_cast<size_t>(hi)] - x[static_cast<size_t>(lo)]};
        if (std::hypot(t[0], t[1]) >= p.min_chord)
            break;
    }
    return t;
}

int columns(const CurveSpan& s) {
    return s.last - s.first + 1;
}

// Merges short noise spans into their neighbours within one run, shortest first.
void mergeNoise(std::vector<CurveSpan>& spans, const AlignedCurve& a, const SegmentationParams& p) {
    auto isNoise = [&](const CurveSpan& s) {
        const double len =
            std::hypot(a.z[static_cast<size_t>(s.last)] - a.z[static_cast<size_t>(s.first)],
                       a.x[static_cast<size_t>(s.last)] - a.x[static_cast<size_t>(s.first)]);
        return columns(s) < p.min_span_columns && len < p.min_span_length;
    };
    for (;;) {
        int pick = -1;
        for (int i = 0; i < static_cast<int>(spans.size()); ++i) {
            const CurveSpan& s = spans[static_cast<size_t>(i)];
            const bool left = i > 0 && spans[static_cast<size_t>(i - 1)].last + 1 == s.first;
            const bool right = i + 1 < static_cast<int>(spans.size()) &&
                               spans[static_cast<size_t>(i + 1)].first == s.last + 1;
            if ((left || right) && isNoise(s) &&
                (pick < 0 || columns(s) < columns(spans[static_cast<size_t>(pick)])))
                pick = i;
        }
        if (pick < 0)
            return;
        const size_t i = static_cast<size_t>(pick);
        const bool left = i > 0 && spans[i - 1].last + 1 == spans[i].first;
        const bool right = i + 1 < spans.size() && spans[i + 1].first == spans[i].last + 1;
        if (left && right && spans[i - 1].slope == spans[i + 1].slope) {
            spans[i - 1].last = spans[i + 1].last; // a blip inside one span
            spans.erase(spans.begin() + static_cast<std::ptrdiff_t>(i),
                        spans.begin() + static_cast<std::ptrdiff_t>(i + 2));
        } else if (left && (!right || columns(spans[i - 1]) >= columns(spans[i + 1]))) {
            spans[i - 1].last = spans[i].last;
            spans.erase(spans.begin() + static_cast<std::ptrdiff_t>(i));
        } else {
            spans[i + 1].first = spans[i].first;
            spans.erase(spans.begin() + static_cast<std::ptrdiff_t>(i));
        }
    }
}

} // namespace

double estimateCorridorAxis(const DepthCurve& curve, const SegmentationParams& params) {
    // A histogram of tangent directions in 1° bins; walls parallel to the corridor fill one bin
    // over hundreds of columns, while occlusion edges (along rays) take a few columns each.
    constexpr double kBin = kPi / 180.0;
    const int half = std::max(1, static_cast<int>(std::ceil(params.max_axis_angle / kBin)));
    std::vector<double> hist(static_cast<size_t>(2 * half + 1), 0.0);
    std::vector<double> angles;
    angles.reserve(curve.valid.size());
    for (const Run& run : surfaceRuns(curve, params.edge_jump)) {
        for (int u = run.first; u < run.end; ++u) {
            const auto t = tangent(curve.z, curve.x, run, u, params);
            if (std::hypot(t[0], t[1]) <= 0.0)
                continue;
            const double phi = wrapHalfTurn(std::atan2(t[1], t[0]));
            if (std::abs(phi) > params.max_axis_angle)
                continue;
            angles.push_back(phi);
            hist[static_cast<size_t>(std::lround(phi / kBin) + half)] += 1.0;
        }
    }
    if (angles.size() < 10)
        return 0.0;
    int peak = 0;
    double best = -1.0;
    for (int b = 0; b < static_cast<int>(hist.size()); ++b) {
        const double left = b > 0 ? hist[static_cast<size_t>(b - 1)] : 0.0;
        const double right =
            b + 1 < static_cast<int>(hist.size()) ? hist[static_cast<size_t>(b + 1)] : 0.0;
        const double v = left + 2.0 * hist[static_cast<size_t>(b)] + right;
        if (v > best) {
            best = v;
            peak = b;
        }
    }
    // Refine with the mean of the directions near the peak.
    const double centre = (peak - half) * kBin;
    double sum = 0.0;
    int count = 0;
    for (double phi : angles) {
        if (std::abs(phi - centre) <= 2.5 * kBin) {
            sum += phi;
            ++count;
        }
    }
    return count > 0 ? sum / count : centre;
}

AlignedCurve alignCurve(const DepthCurve& curve, double axis) {
    const double c = std::cos(axis), s = std::sin(axis);
    AlignedCurve a;
    a.z.assign(curve.z.size(), 0.0);
    a.x.assign(curve.x.size(), 0.0);
    for (size_t i = 0; i < curve.valid.size(); ++i) {
        if (!curve.valid[i])
            continue;
        a.z[i] = curve.z[i] * c + curve.x[i] * s;
        a.x[i] = -curve.z[i] * s + curve.x[i] * c;
    }
    return a;
}

std::vector<CurveSpan> segmentCurve(const DepthCurve& curve, const SegmentationParams& params) {
    return segmentCurve(curve, estimateCorridorAxis(curve, params), params);
}

std::vector<CurveSpan> segmentCurve(const DepthCurve& curve, double axis,
                                    const SegmentationParams& params) {
    const AlignedCurve a = alignCurve(curve, axis);
    const double flat = std::tan(params.flat_angle);
    const int n = static_cast<int>(curve.valid.size());
    std::vector<int> label(static_cast<size_t>(n), 0);
    for (const Run& run : surfaceRuns(curve, params.edge_jump)) {
        for (int u = run.first; u < run.end; ++u) {
            const auto t = tangent(a.z, a.x, run, u, params);
            int& l = label[static_cast<size_t>(u)];
            l = t[1] > flat * std::abs(t[0]) ? 1 : t[1] < -flat * std::abs(t[0]) ? -1 : 0;
        }
    }
    // An occlusion edge is a step of x between two columns (Fig. 3(b)'s BC): both columns take
    // its sign, whatever the direction of the ray it runs along.
    for (int u = 0; u + 1 < n; ++u) {
        if (!curve.valid[static_cast<size_t>(u)] || !curve.valid[static_cast<size_t>(u + 1)] ||
            !isJump(curve, u, params.edge_jump))
            continue;
        const double dx = a.x[static_cast<size_t>(u + 1)] - a.x[static_cast<size_t>(u)];
        label[static_cast<size_t>(u)] = label[static_cast<size_t>(u + 1)] = dx < 0.0 ? -1 : 1;
    }
    std::vector<CurveSpan> spans;
    for (int u = 0; u < n; ++u) {
        if (!curve.valid[static_cast<size_t>(u)])
            continue;
        const Slope slope = static_cast<Slope>(label[static_cast<size_t>(u)]);
        if (!spans.empty() && spans.back().slope == slope && spans.back().last + 1 == u)
            spans.back().last = u;
        else
            spans.push_back({u, u, slope});
    }
    mergeNoise(spans, a, params);
    return spans;
}

} // namespace waymark
