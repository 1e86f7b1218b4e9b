#include "topo/depth_curve.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace waymark {

std::vector<double> bandMedianDepths(const DepthFrame& frame, int bandRows) {
    const cv::Mat1f& depth = frame.depth;
    std::vector<double> out(static_cast<size_t>(depth.cols), 0.0);
    const int band = std::max(1, bandRows);
    const int centre = static_cast<int>(std::lround(frame.camera.cy));
    const int top = std::max(centre - band / 2 - frame.first_row, 0);
    const int bottom = std::min(centre - band / 2 + band - frame.first_row, depth.rows);
    std::vector<float> values;
    values.reserve(static_cast<size_t>(band));
    for (int c = 0; c < depth.cols; ++c) {
        values.clear();
        for (int r = top; r < bottom; ++r) {
            const float v = depth(r, c);
            if (v > 0.0f && std::isfinite(v))
                values.push_back(v);
        }
        if (values.empty())
            continue;
        const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
        std::nth_element(values.begin(), mid, values.end());
        double m = *mid;
        if (values.size() % 2 == 0) // the mean of the two middle values
            m = 0.5 * (m + *std::max_element(values.begin(), mid));
        out[static_cast<size_t>(c)] = m;
    }
    return out;
}

int fillGaps(std::vector<double>& values, std::vector<char>& valid, int maxGap, double edgeRatio) {
    const int n = static_cast<int>(values.size());
    int filled = 0, last = -1; // last valid index seen
    for (int i = 0; i < n; ++i) {
        if (!valid[static_cast<size_t>(i)])
            continue;
        const int gap = i - last - 1;
        if (last >= 0 && gap > 0 && gap <= maxGap) {
            const double a = values[static_cast<size_t>(last)], b = values[static_cast<size_t>(i)];
            const bool edge =
                edgeRatio > 0.0 && std::max(a, b) > (1.0 + edgeRatio) * std::min(a, b);
            for (int k = last + 1; k < i; ++k) {
                const double t = static_cast<double>(k - last) / (i - last);
                values[static_cast<size_t>(k)] = edge ? std::min(a, b) : a + t * (b - a);
                valid[static_cast<size_t>(k)] = 1;
            }
            filled += gap;
        }
        last = i;
    }
    return filled;
}

namespace {

double tricube(double u) {
    if (u >= 1.0)
        return 0.0;
    const double t = 1.0 - u * u * u;
    return t * t * t;
}

double bisquare(double u) {
    if (u >= 1.0)
        return 0.0;
    const double t = 1.0 - u * u;
    return t * t;
}

// The weighted local line at xs[i] over xs[lo, lo + k), tricube weights times `robust` (when
// given); nothing when every weight is 0.
std::optional<double> localFit(const std::vector<double>& xs, const std::vector<double>& ys, int lo,
                               int k, int i, const std::vector<double>* robust) {
    const double xi = xs[static_cast<size_t>(i)];
    const double h =
        std::max(xi - xs[static_cast<size_t>(lo)], xs[static_cast<size_t>(lo + k - 1)] - xi) *
            1.001 +
        1e-12;
    double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int j = lo; j < lo + k; ++j) {
        const double dx = xs[static_cast<size_t>(j)] - xi;
        double w = tricube(std::abs(dx) / h);
        if (robust)
            w *= (*robust)[static_cast<size_t>(j)];
        const double y = ys[static_cast<size_t>(j)];
        sw += w;
        sx += w * dx;
        sy += w * y;
        sxx += w * dx * dx;
        sxy += w * dx * y;
    }
    if (sw <= 0.0)
        return std::nullopt;
    const double den = sw * sxx - sx * sx;
    if (std::abs(den) <= 1e-12 * sw * sw * (h * h))
        return sy / sw; // one abscissa only: the weighted mean
    const double slope = (sw * sxy - sx * sy) / den;
    return (sy - slope * sx) / sw; // the line at dx = 0
}

// One LOWESS pass: the local linear fit at every point with extra per-point weights `robust`.
std::vector<double> lowessPass(const std::vector<double>& xs, const std::vector<double>& ys, int k,
                               const std::vector<double>& robust) {
    const int n = static_cast<int>(xs.size());
    std::vector<double> fit(static_cast<size_t>(n));
    int lo = 0;
    for (int i = 0; i < n; ++i) {
        // Slide the window of k nearest neighbours (xs ascending, so it only moves right).
        while (lo + k < n && xs[static_cast<size_t>(lo + k)] - xs[static_cast<size_t>(i)] <
                                 xs[static_cast<size_t>(i)] - xs[static_cast<size_t>(lo)])
            ++lo;
        // Every neighbour rejected as an outlier: the plain fit, so that its residual stays
        // large and the next pass keeps rejecting them.
        std::optional<double> f = localFit(xs, ys, lo, k, i, &robust);
        if (!f)
            f = localFit(xs, ys, lo, k, i, nullptr);
        fit[static_cast<size_t>(i)] = f.value_or(ys[static_cast<size_t>(i)]);
    }
    return fit;
}

} // namespace

std::vector<double> lowess(const std::vector<double>& xs, const std::vector<double>& ys, int window,
                           int iterations) {
    const int n = static_cast<int>(xs.size());
    if (n < 3)
        return ys;
    const int k = std::clamp(window, 2, n);
    std::vector<double> robust(static_cast<size_t>(n), 1.0);
    std::vector<double> fit = lowessPass(xs, ys, k, robust);
    std::vector<double> absRes(static_cast<size_t>(n));
    double scale = 0.0; // mean |y|
    for (double y : ys)
        scale += std::abs(y) / n;
    for (int it = 0; it < iterations; ++it) {
        for (int i = 0; i < n; ++i)
            absRes[static_cast<size_t>(i)] =
                std::abs(ys[static_cast<size_t>(i)] - fit[static_cast<size_t>(i)]);
        std::vector<double> sorted = absRes;
        const auto mid = sorted.begin() + n / 2;
        std::nth_element(sorted.begin(), mid, sorted.end());
        double s = *mid;
        if (s <= 1e-12 * (1.0 + scale)) {
            // Most residuals are 0 (clean data around a few outliers): their mean scales instead.
            s = 0.0;
            for (double r : absRes)
                s += r;
            s /= n;
        }
        if (s <= 1e-12 * (1.0 + scale)) // residuals all ~0: nothing to robustify
            break;
        // Never below the data's own precision (float depths): rounding is no outlier.
        s = std::max(s, 1e-6 * scale);
        for (int i = 0; i < n; ++i)
            robust[static_cast<size_t>(i)] = bisquare(absRes[static_cast<size_t>(i)] / (6.0 * s));
        fit = lowessPass(xs, ys, k, robust);
    }
    return fit;
}

DepthCurve extractDepthCurve(const DepthFrame& frame, const DepthCurveParams& params) {
    const std::vector<double> depth = bandMedianDepths(frame, params.band_rows);
    const int n = static_cast<int>(depth.size());
    DepthCurve curve;
    curve.x.assign(static_cast<size_t>(n), 0.0);
    curve.z.assign(static_cast<size_t>(n), 0.0);
    curve.measured.assign(static_cast<size_t>(n), 0);
    std::vector<double> inverse(static_cast<size_t>(n), 0.0);
    for (int u = 0; u < n; ++u) {
        if (depth[static_cast<size_t>(u)] > 0.0) {
            curve.measured[static_cast<size_t>(u)] = 1;
            inverse[static_cast<size_t>(u)] = 1.0 / depth[static_cast<size_t>(u)];
        }
    }
    curve.valid = curve.measured;
    fillGaps(inverse, curve.valid, params.max_gap_columns, params.edge_jump);

    // Smooth each piece of valid columns on its own: across a long gap or an occlusion edge lie
    // unrelated surfaces.
    const int window = std::max(3, static_cast<int>(std::lround(params.lowess_fraction * n)));
    auto edgeBetween = [&](int a, int b) {
        const double wa = inverse[static_cast<size_t>(a)], wb = inverse[static_cast<size_t>(b)];
        return std::max(wa, wb) > (1.0 + params.edge_jump) * std::min(wa, wb);
    };
    std::vector<double> xs, ys;
    for (int u = 0; u < n;) {
        if (!curve.valid[static_cast<size_t>(u)]) {
            ++u;
            continue;
        }
        int end = u + 1;
        while (end < n && curve.valid[static_cast<size_t>(end)] && !edgeBetween(end - 1, end))
            ++end;
        xs.clear();
        ys.clear();
        for (int c = u; c < end; ++c) {
            xs.push_back(c);
            ys.push_back(inverse[static_cast<size_t>(c)]);
        }
        const std::vector<double> smooth = lowess(xs, ys, window, params.lowess_iterations);
        for (int c = u; c < end; ++c)
            inverse[static_cast<size_t>(c)] = smooth[static_cast<size_t>(c - u)];
        u = end;
    }

    const CameraIntrinsics& cam = frame.camera;
    for (int u = 0; u < n; ++u) {
        const size_t i = static_cast<size_t>(u);
        if (!curve.valid[i])
            continue;
        if (inverse[i] <= 0.0) { // smoothing overshot past infinity: no point here
            curve.valid[i] = 0;
            continue;
        }
        const double d = 1.0 / inverse[i];
        curve.z[i] = d;
        curve.x[i] = d * (u - cam.cx) / cam.fx;
    }
    return curve;
}

double halfWidthFromMinDepth(double dMin, double halfFov) {
    return dMin * std::sin(halfFov);
}

std::optional<std::pair<double, double>> columnRayModel(const DepthCurve& curve) {
    int a = -1, b = -1;
    for (int u = 0; u < static_cast<int>(curve.valid.size()); ++u) {
        if (curve.valid[static_cast<size_t>(u)] && curve.z[static_cast<size_t>(u)] > 0.0) {
            if (a < 0)
                a = u;
            b = u;
        }
    }
    if (a < 0 || b <= a)
        return std::nullopt;
    const double sa = curve.x[static_cast<size_t>(a)] / curve.z[static_cast<size_t>(a)];
    const double sb = curve.x[static_cast<size_t>(b)] / curve.z[static_cast<size_t>(b)];
    const double slope = (sb - sa) / (b - a);
    return std::pair{slope, sa - slope * a};
}

} // namespace waymark
