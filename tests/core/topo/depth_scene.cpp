#include "depth_scene.hpp"

#include <cmath>
#include <limits>
#include <random>

namespace waymark::test {

CameraIntrinsics sceneCamera(const DepthSceneOptions& o) {
    CameraIntrinsics c;
    c.width = o.width;
    c.height = o.height;
    c.cx = (o.width - 1) / 2.0;
    c.cy = (o.height - 1) / 2.0;
    c.fx = c.fy = (o.width / 2.0) / std::tan(o.hfov_deg * kPi / 360.0);
    c.k1 = c.k2 = c.p1 = c.p2 = c.k3 = 0.0;
    return c;
}

namespace {

// Distance along `dir` (forward component 1, so the optical-axis depth) from `p` to the nearest
// wall, or infinity.
double castRay(const std::vector<WallSegment>& walls, const Eigen::Vector2d& p,
               const Eigen::Vector2d& dir) {
    double best = std::numeric_limits<double>::infinity();
    for (const WallSegment& w : walls) {
        const Eigen::Vector2d e = w.b - w.a;
        const double den = dir.x() * e.y() - dir.y() * e.x();
        if (std::abs(den) < 1e-12)
            continue;
        const Eigen::Vector2d q = w.a - p;
        const double t = (q.x() * e.y() - q.y() * e.x()) / den;
        const double s = (q.x() * dir.y() - q.y() * dir.x()) / den;
        if (t > 1e-9 && s >= 0.0 && s <= 1.0)
            best = std::min(best, t);
    }
    return best;
}

} // namespace

DepthFrame renderDepthFrame(const std::vector<WallSegment>& walls, const Pose2& camera,
                            const DepthSceneOptions& o) {
    DepthFrame frame;
    frame.camera = sceneCamera(o);
    const int centre = static_cast<int>(std::lround(frame.camera.cy));
    const int rows = std::min(o.band_rows, o.height);
    frame.first_row = std::max(0, centre - rows / 2);
    frame.depth = cv::Mat1f(rows, o.width, 0.0f);

    std::mt19937 rng(o.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::uniform_int_distribution<int> runLength(3, 12);
    const Eigen::Vector2d forward(std::cos(camera.theta), std::sin(camera.theta));
    const Eigen::Vector2d right(std::sin(camera.theta), -std::cos(camera.theta));
    int gapLeft = 0;
    for (int u = 0; u < o.width; ++u) {
        const double s = (u - frame.camera.cx) / frame.camera.fx;
        const double d = castRay(walls, camera.t, forward + s * right);
        if (gapLeft == 0 && o.gap_run_probability > 0.0 && uni(rng) < o.gap_run_probability)
            gapLeft = runLength(rng);
        const bool runGap = gapLeft > 0;
        if (gapLeft > 0)
            --gapLeft;
        for (int r = 0; r < rows; ++r) {
            if (!(d <= o.max_range) || runGap || uni(rng) < o.gap_probability)
                continue;
            const double noisy = d + o.noise_per_m2 * d * d * gauss(rng);
            frame.depth(r, u) = static_cast<float>(std::max(noisy, 0.05));
        }
    }
    return frame;
}

std::vector<WallSegment> junctionLayout(CorridorType type, double jx, double hw) {
    const bool left = type & 4, front = type & 2, right = type & 1;
    const double w = 2.0 * hw, far = 12.0;
    const double x0 = jx, x1 = jx + w;
    std::vector<WallSegment> walls{{{-10, hw}, {x0, hw}}, {{-10, -hw}, {x0, -hw}}};
    auto add = [&](double ax, double ay, double bx, double by) {
        walls.push_back({{ax, ay}, {bx, by}});
    };
    if (left) { // a branch towards +y
        add(x0, hw, x0, hw + far);
        add(x1, hw, x1, hw + far);
        add(x0, hw + far, x1, hw + far);
    } else {
        add(x0, hw, x1, hw);
    }
    if (right) {
        add(x0, -hw, x0, -hw - far);
        add(x1, -hw, x1, -hw - far);
        add(x0, -hw - far, x1, -hw - far);
    } else {
        add(x0, -hw, x1, -hw);
    }
    if (front) {
        add(x1, hw, x1 + far, hw);
        add(x1, -hw, x1 + far, -hw);
        add(x1 + far, -hw, x1 + far, hw);
    } else {
        add(x1, -hw, x1, hw);
    }
    return walls;
}

std::vector<WallSegment> doorRecessLayout(double rx, bool leftSide, double width, double depth,
                                          double hw) {
    const double y = leftSide ? hw : -hw, back = leftSide ? hw + depth : -hw - depth;
    return {{{-10, -y}, {30, -y}}, // the other wall
            {{-10, y}, {rx, y}},
            {{rx, y}, {rx, back}},
            {{rx, back}, {rx + width, back}},
            {{rx + width, back}, {rx + width, y}},
            {{rx + width, y}, {30, y}}};
}

} // namespace waymark::test
