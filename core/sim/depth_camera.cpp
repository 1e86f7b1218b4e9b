#include "sim/depth_camera.hpp"

#include <algorithm>
#include <cmath>

namespace waymark {

CameraIntrinsics DepthCameraSpec::intrinsics() const {
    CameraIntrinsics c;
    c.width = width;
    c.height = height;
    c.cx = 0.5 * (width - 1);
    c.cy = 0.5 * (height - 1);
    c.fx = 0.5 * width / std::tan(0.5 * hfov_deg * M_PI / 180.0);
    c.fy = 0.5 * height / std::tan(0.5 * vfov_deg * M_PI / 180.0);
    c.k1 = c.k2 = c.p1 = c.p2 = c.k3 = 0.0;
    return c;
}

DepthFrame renderDepth(const std::vector<WallSegment>& walls, double ceilingHeight,
                       const Pose2& pose, const DepthCameraSpec& spec, int firstRow, int rows,
                       std::mt19937& rng, double t) {
    const CameraIntrinsics cam = spec.intrinsics();
    firstRow = std::clamp(firstRow, 0, spec.height);
    rows = std::clamp(rows, 0, spec.height - firstRow);
    DepthFrame frame;
    frame.t = t;
    frame.first_row = firstRow;
    frame.camera = cam;
    frame.depth = cv::Mat1f(rows, spec.width, 0.0f);

    const Eigen::Vector2d fwd(std::cos(pose.theta), std::sin(pose.theta));
    const Eigen::Vector2d right(fwd.y(), -fwd.x());
    std::vector<ColumnHit> hits;
    castWallColumns(walls, pose.t, fwd, right, spec.width, cam.cx, cam.fx, hits);

    // Per column: the wall's depth, or nothing where the wall returns no light (grazing).
    const double cosGrazing = std::cos(spec.grazing_deg * M_PI / 180.0);
    std::vector<double> wallDepth(size_t(spec.width), 0.0);
    for (int u = 0; u < spec.width; ++u) {
        const ColumnHit& h = hits[size_t(u)];
        if (h.wall < 0)
            continue;
        const WallSegment& w = walls[size_t(h.wall)];
        const Eigen::Vector2d e = (w.b - w.a).normalized(), n(-e.y(), e.x());
        const Eigen::Vector2d ray = (fwd + ((u - cam.cx) / cam.fx) * right).normalized();
        if (std::abs(ray.dot(n)) < cosGrazing)
            continue;
        wallDepth[size_t(u)] = h.depth;
    }
    // Shadowing: the projector and the sensor are apart, so the far side of a jump is lost.
    std::vector<char> shadow(size_t(spec.width), 0);
    for (int u = 0; u + 1 < spec.width; ++u) {
        const double a = wallDepth[size_t(u)], b = wallDepth[size_t(u + 1)];
        if (a <= 0 || b <= 0 || std::abs(a - b) < 0.1 * std::min(a, b))
            continue;
        const int dir = a > b ? -1 : 1; // toward the farther side
        for (int k = 0; k < spec.edge_gap_px; ++k) {
            const int v = (dir < 0 ? u : u + 1) + dir * k;
            if (v >= 0 && v < spec.width)
                shadow[size_t(v)] = 1;
        }
    }

    std::normal_distribution<double> unit(0.0, 1.0);
    std::uniform_real_distribution<double> chance(0.0, 1.0);
    for (int r = 0; r < rows; ++r) {
        const double tanUp = -((firstRow + r) - cam.cy) / cam.fy;
        float* out = frame.depth.ptr<float>(r);
        for (int u = 0; u < spec.width; ++u) {
            const double hit = hits[size_t(u)].depth; // 1e9 when no wall is in the way
            double z = shadow[size_t(u)] ? 0.0 : wallDepth[size_t(u)];
            // A ray that reaches the floor or the ceiling before the wall measures those.
            if (tanUp < 0 && spec.height_m + hit * tanUp < 0)
                z = spec.height_m / -tanUp;
            else if (tanUp > 0 && spec.height_m + hit * tanUp > ceilingHeight)
                z = (ceilingHeight - spec.height_m) / tanUp;
            if (z < spec.min_range || z > spec.max_range)
                continue;
            if (spec.noise) {
                if (chance(rng) < spec.dropout)
                    continue;
                const double sd = spec.noise_base + spec.noise_quad * (z - 0.4) * (z - 0.4);
                z += sd * unit(rng);
            }
            out[u] = float(z);
        }
    }
    return frame;
}

} // namespace waymark
