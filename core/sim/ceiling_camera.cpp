#include "sim/ceiling_camera.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace waymark {
namespace {

constexpr int kShift = 8; // sub-pixel bits for cv::fillConvexPoly

// Returns the undistorted pixel of a ceiling point given in the robot frame.
Eigen::Vector2d ceilingToPixel(const Eigen::Vector2d& robotFrame, double metresPerPixel,
                               const CameraIntrinsics& c) {
    return robotAxesToPixel(robotFrame / metresPerPixel, c);
}

// Returns `p` (undistorted pixel) as its distorted pixel position.
cv::Point2d distortPixel(const Eigen::Vector2d& p, const CameraIntrinsics& c) {
    const double x = (p.x() - c.cx) / c.fx, y = (p.y() - c.cy) / c.fy;
    const double r2 = x * x + y * y;
    const double radial = 1 + c.k1 * r2 + c.k2 * r2 * r2 + c.k3 * r2 * r2 * r2;
    const double xd = x * radial + 2 * c.p1 * x * y + c.p2 * (r2 + 2 * x * x);
    const double yd = y * radial + c.p1 * (r2 + 2 * y * y) + 2 * c.p2 * x * y;
    return {c.cx + c.fx * xd, c.cy + c.fy * yd};
}

} // namespace

CeilingCamera::CeilingCamera(CeilingCameraSpec spec, unsigned seed)
    : spec_(std::move(spec)), rng_(seed == 0 ? 0x9e3779b9u : seed) {
    const auto& c = spec_.intrinsics;
    // For every distorted output pixel, where it comes from in the ideal image.
    std::vector<cv::Point2d> grid;
    grid.reserve(static_cast<size_t>(c.width) * c.height);
    for (int v = 0; v < c.height; ++v)
        for (int u = 0; u < c.width; ++u)
            grid.emplace_back(u, v);
    const auto ideal = undistortPixels(grid, c);
    mapX_.create(c.height, c.width, CV_32F);
    mapY_.create(c.height, c.width, CV_32F);
    vignette_.create(c.height, c.width, CV_32F);
    const double rmax2 = c.cx * c.cx + c.cy * c.cy;
    for (int v = 0; v < c.height; ++v)
        for (int u = 0; u < c.width; ++u) {
            const auto& p = ideal[static_cast<size_t>(v) * c.width + u];
            // The ideal image carries a margin of width/4 on every side.
            mapX_.at<float>(v, u) = static_cast<float>(p.x + c.width / 4);
            mapY_.at<float>(v, u) = static_cast<float>(p.y + c.width / 4);
            const double r2 = ((u - c.cx) * (u - c.cx) + (v - c.cy) * (v - c.cy)) / rmax2;
            vignette_.at<float>(v, u) = static_cast<float>(1.0 - spec_.vignetting * r2);
        }
}

double CeilingCamera::trueMetresPerPixel(const World& world) const {
    return (world.ceiling.height - spec_.mount_height) / spec_.intrinsics.fx;
}

std::vector<VisibleLight> CeilingCamera::visibleLights(const World& world,
                                                       const Pose2& truePose) const {
    const auto& c = spec_.intrinsics;
    const double r = trueMetresPerPixel(world);
    const Pose2 toRobot = truePose.inverse();
    std::vector<VisibleLight> out;
    for (const auto& light : world.lights) {
        const Pose2 inRobot = toRobot * Pose2(light.x, light.y, light.theta);
        const Eigen::Vector2d centre = ceilingToPixel(inRobot.t, r, c);
        if (centre.x() < 0 || centre.y() < 0 || centre.x() >= c.width || centre.y() >= c.height)
            continue;
        VisibleLight vis;
        vis.id = light.id;
        vis.centre_px = centre;
        const Eigen::Vector2d along(std::cos(inRobot.theta), std::sin(inRobot.theta));
        const Eigen::Vector2d dirPx = robotAxesToPixel(along, c) - robotAxesToPixel({0, 0}, c);
        vis.angle_image = wrapHalfTurn(std::atan2(dirPx.y(), dirPx.x()));
        vis.inside = true;
        const Eigen::Vector2d side(-along.y(), along.x());
        for (int sx : {-1, 1})
            for (int sy : {-1, 1}) {
                const Eigen::Vector2d corner =
                    inRobot.t + sx * 0.5 * light.length * along + sy * 0.5 * light.width * side;
                const cv::Point2d d = distortPixel(ceilingToPixel(corner, r, c), c);
                if (d.x < 1 || d.y < 1 || d.x > c.width - 2 || d.y > c.height - 2)
                    vis.inside = false;
            }
        out.push_back(vis);
    }
    return out;
}

cv::Mat CeilingCamera::render(const World& world, const Pose2& truePose) {
    const auto& c = spec_.intrinsics;
    const double r = trueMetresPerPixel(world);
    const Pose2 toRobot = truePose.inverse();
    // The ideal image is rendered with a margin so that distortion pulls in content from
    // outside the frame.
    const int margin = c.width / 4;
    // Frame buffers are members, reused: fresh multi-megabyte allocations per frame cost page
    // faults that made rendering 15x slower in a long-running process.
    cv::Mat& ideal = ideal_;
    ideal.create(c.height + 2 * margin, c.width + 2 * margin, CV_32F);
    ideal.setTo(cv::Scalar(spec_.ceiling_level));
    const Eigen::Vector2d offset(margin, margin);

    if (spec_.glare) {
        for (const auto& w : world.windows) {
            const Eigen::Vector2d centre =
                ceilingToPixel(toRobot * Eigen::Vector2d(w.x, w.y), r, c);
            const double sigma = w.radius / r;
            if ((centre - Eigen::Vector2d(c.cx, c.cy)).norm() > 4 * sigma + c.width)
                continue;
            cv::Mat& blob = blob_;
            blob.create(ideal.size(), CV_32F);
            for (int v = 0; v < blob.rows; ++v) {
                auto* row = blob.ptr<float>(v);
                for (int u = 0; u < blob.cols; ++u) {
                    const double du = u - margin - centre.x(), dv = v - margin - centre.y();
                    row[u] = static_cast<float>(
                        w.intensity * 255.0 * std::exp(-(du * du + dv * dv) / (2 * sigma * sigma)));
                }
            }
            ideal += blob;
        }
    }

    // Anti-aliased filling only works on 8-bit images: draw coverage there, then blend.
    cv::Mat& coverage = coverage_;
    coverage.create(ideal.size(), CV_8U);
    coverage.setTo(cv::Scalar(0));
    const auto scale = static_cast<double>(1 << kShift);
    for (const auto& light : world.lights) {
        const Pose2 inRobot = toRobot * Pose2(light.x, light.y, light.theta);
        if (inRobot.t.norm() / r > c.width + c.height)
            continue;
        const Eigen::Vector2d along(std::cos(inRobot.theta), std::sin(inRobot.theta));
        const Eigen::Vector2d side(-along.y(), along.x());
        std::vector<cv::Point> poly;
        for (auto [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
            const Eigen::Vector2d corner =
                inRobot.t + sx * 0.5 * light.length * along + sy * 0.5 * light.width * side;
            // fillConvexPoly puts integer coordinates on pixel centres.
            const Eigen::Vector2d p = ceilingToPixel(corner, r, c) + offset;
            poly.emplace_back(cvRound(p.x() * scale), cvRound(p.y() * scale));
        }
        cv::fillConvexPoly(coverage, poly, cv::Scalar(255), cv::LINE_AA, kShift);
    }
    coverage.convertTo(coverageF_, CV_32F, (spec_.light_level - spec_.ceiling_level) / 255.0);
    ideal += coverageF_;

    cv::Mat& distorted = distorted_;
    cv::remap(ideal, distorted, mapX_, mapY_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    if (spec_.blur_sigma > 0)
        cv::GaussianBlur(distorted, distorted, {0, 0}, spec_.blur_sigma);
    cv::multiply(distorted, vignette_, distorted, spec_.exposure);
    noise_.create(distorted.size(), CV_32F);
    rng_.fill(noise_, cv::RNG::NORMAL, 0.0, spec_.noise_sd);
    distorted += noise_;
    cv::Mat out;
    distorted.convertTo(out, CV_8U); // saturates
    return out;
}

} // namespace waymark
