#include "sim/head_camera.hpp"

#include "markers/head_geometry.hpp"
#include "sim/code_render.hpp"
#include "sim/wall_raycast.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace waymark {
namespace {

constexpr double kDegree = kPi / 180.0;
constexpr int kSymbolSide = 10;          // the paper's 10x10 symbols
constexpr double kOcclusionSlack = 0.03; // a code sits on its wall: equal depth is visible

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

// A cheap integer hash for procedural textures (tile shades), stable across platforms.
std::uint32_t hash2(int x, int y) {
    std::uint32_t h = std::uint32_t(x) * 0x8da6b343u ^ std::uint32_t(y) * 0xd8163841u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    return h ^ (h >> 15);
}

Eigen::Isometry3d lift(const Pose2& p) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    t.translation() = Eigen::Vector3d(p.x(), p.y(), 0.0);
    return t;
}

std::uint8_t clampGrey(double v) {
    return std::uint8_t(std::clamp(v, 0.0, 255.0));
}

} // namespace

CameraIntrinsics HeadCameraSpec::intrinsics() const {
    CameraIntrinsics c;
    c.width = width;
    c.height = height;
    c.fx = 0.5 * width / std::tan(0.5 * hfov_deg * kDegree);
    c.fy = 0.5 * height / std::tan(0.5 * vfov_deg * kDegree);
    c.cx = 0.5 * (width - 1);
    c.cy = 0.5 * (height - 1);
    c.k1 = c.k2 = c.p1 = c.p2 = c.k3 = 0.0;
    return c;
}

HeadCameraRenderer::HeadCameraRenderer(const World& world, const HeadCameraSpec& spec,
                                       std::uint32_t scene_seed)
    : world_(world), spec_(spec), camera_(spec.intrinsics()), walls_(worldWalls(world)) {
    std::mt19937 rng(scene_seed);
    std::uniform_real_distribution<double> tone(0.92, 1.04);
    for (const auto& w : walls_) {
        // Light from one side of the building: walls facing it are brighter.
        const double angle = std::atan2(w.b.y() - w.a.y(), w.b.x() - w.a.x());
        wall_shade_.push_back((0.82 + 0.14 * std::cos(2.0 * angle - 0.6)) * tone(rng));
    }
    placeDistractors(scene_seed);
    hits_.resize(size_t(spec_.width));
    visible_.assign(size_t(spec_.width), 1);
    row_depth_.resize(size_t(spec_.height));
    transposed_.create(spec_.width, spec_.height, CV_8UC1);
    vignette_.resize(size_t(spec_.width) * size_t(spec_.height));
    const double r2max = camera_.cx * camera_.cx + camera_.cy * camera_.cy;
    for (int v = 0; v < spec_.height; ++v)
        for (int u = 0; u < spec_.width; ++u) {
            const double du = u - camera_.cx, dv = v - camera_.cy;
            vignette_[size_t(v) * size_t(spec_.width) + size_t(u)] =
                float((du * du + dv * dv) / r2max);
        }
    std::mt19937 noiseRng(scene_seed ^ 0x5eedu);
    std::normal_distribution<double> gauss(0.0, 32.0);
    noise_.resize(2 * size_t(spec_.width) * size_t(spec_.height));
    for (auto& n : noise_)
        n = std::int8_t(std::clamp(gauss(noiseRng), -127.0, 127.0));
}

void HeadCameraRenderer::placeDistractors(std::uint32_t seed) {
    std::mt19937 rng(seed * 7919u + 13u);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    auto in = [&](double lo, double hi) { return lo + (hi - lo) * uni(rng); };
    auto grey = [&](double lo, double hi) { return std::uint8_t(in(lo, hi)); };
    patches_.assign(walls_.size(), {});
    for (size_t w = 0; w < walls_.size(); ++w) {
        const Eigen::Vector2d a = walls_[w].a, e = walls_[w].b - walls_[w].a;
        const double len = e.norm();
        if (len < 0.2)
            continue;
        const Eigen::Vector2d u = e / len;
        // Codes on this wall keep a clear margin, so a distractor never touches a quiet zone.
        std::vector<std::array<double, 4>> keepOut;
        for (const auto& c : world_.codes) {
            const Eigen::Vector2d p(c.x, c.y);
            const double s = (p - a).dot(u);
            const double off = std::abs(cross2(u, p - a));
            if (off < 0.15 && s > -0.3 && s < len + 0.3) {
                const double m = 0.5 * c.size + 0.12;
                keepOut.push_back({s - m, s + m, c.z - m, c.z + m});
            }
        }
        const int count = int(len / 1.1) + int(uni(rng) * 2.0);
        for (int k = 0; k < count; ++k) {
            std::vector<WallPatch> item;
            const double s = in(0.1, len - 0.1), h = in(0.3, 1.6);
            switch (int(uni(rng) * 5.0)) {
            case 0: { // a dark square about a code's size
                const double side = in(0.04, 0.12);
                item.push_back({s, s + side, h, h + side, grey(15, 70)});
                break;
            }
            case 1: { // a box, a sign, a switch plate
                const double bw = in(0.05, 0.4), bh = in(0.03, 0.25);
                item.push_back({s, s + bw, h, h + bh, grey(15, 110)});
                break;
            }
            case 2: { // lines of text: rows of short dark words
                const int lines = 2 + int(uni(rng) * 4);
                const double lh = in(0.012, 0.03);
                for (int l = 0; l < lines; ++l) {
                    double x = s;
                    const double end = s + in(0.1, 0.35);
                    while (x < end) {
                        const double ww = in(0.015, 0.07);
                        item.push_back(
                            {x, x + ww, h - l * 1.8 * lh, h - l * 1.8 * lh + lh, grey(15, 60)});
                        x += ww + 0.6 * lh;
                    }
                }
                break;
            }
            case 3: { // a poster: a sheet with blocks of picture and text
                const double pw = in(0.3, 0.6), ph = in(0.4, 0.8);
                item.push_back({s, s + pw, h - 0.3, h - 0.3 + ph, grey(60, 235)});
                const int blocks = 3 + int(uni(rng) * 4);
                for (int b = 0; b < blocks; ++b) {
                    const double bx = s + in(0.02, pw * 0.7), by = h - 0.3 + in(0.02, ph * 0.7);
                    item.push_back({bx, std::min(s + pw - 0.02, bx + in(0.03, 0.25)), by,
                                    std::min(h - 0.3 + ph - 0.02, by + in(0.02, 0.2)),
                                    grey(10, 250)});
                }
                break;
            }
            default: { // a random module grid: looks like a code to an edge detector
                const double cell = in(0.01, 0.02);
                const int n = 6 + int(uni(rng) * 8);
                for (int r = 0; r < n; ++r)
                    for (int c = 0; c < n; ++c)
                        if (uni(rng) < 0.5)
                            item.push_back({s + c * cell, s + (c + 1) * cell, h + r * cell,
                                            h + (r + 1) * cell, 25});
                break;
            }
            }
            double s0 = 1e9, s1 = -1e9, h0 = 1e9, h1 = -1e9;
            for (const auto& p : item) {
                s0 = std::min(s0, p.s0);
                s1 = std::max(s1, p.s1);
                h0 = std::min(h0, p.h0);
                h1 = std::max(h1, p.h1);
            }
            bool clear = s1 < len && h0 > 0.1;
            for (const auto& ko : keepOut)
                clear = clear && (s1 < ko[0] || s0 > ko[1] || h1 < ko[2] || h0 > ko[3]);
            if (clear)
                patches_[w].insert(patches_[w].end(), item.begin(), item.end());
        }
    }
}

const cv::Mat& HeadCameraRenderer::symbolImage(const std::string& label, int module_px) {
    const auto key = std::make_pair(label, module_px);
    auto it = symbols_.find(key);
    if (it != symbols_.end())
        return it->second;
    auto mit = modules_.find(label);
    if (mit == modules_.end())
        mit = modules_.emplace(label, encodeDataMatrix(label, kSymbolSide)).first;
    return symbols_.emplace(key, renderCodeModules(mit->second, module_px, 0)).first->second;
}

void HeadCameraRenderer::castColumns(const Eigen::Vector2d& cam, const Eigen::Vector2d& fwd,
                                     const Eigen::Vector2d& right) {
    castWallColumns(walls_, cam, fwd, right, spec_.width, camera_.cx, camera_.fx, hits_);
}

void HeadCameraRenderer::shadeScene(const Eigen::Vector2d& cam, const Eigen::Vector2d& fwd,
                                    const Eigen::Vector2d& right, bool distractors) {
    const int H = spec_.height;
    const double camH = spec_.height_m;
    const double wallTop = std::max(world_.ceiling.height, camH + 0.1);
    const double fy = camera_.fy, cy = camera_.cy;
    for (int v = 0; v < H; ++v)
        row_depth_[size_t(v)] = std::abs(v - cy) > 1e-6 ? fy / std::abs(v - cy) : 1e9;
    for (int u = 0; u < spec_.width; ++u) {
        std::uint8_t* col = transposed_.ptr<std::uint8_t>(u);
        const ColumnHit& hit = hits_[size_t(u)];
        const Eigen::Vector2d d = fwd + ((u - camera_.cx) / camera_.fx) * right;
        int vTop = int(cy), vBot = int(cy); // wall rows [vTop, vBot)
        if (hit.wall >= 0) {
            vTop = std::clamp(int(std::ceil(cy - fy * (wallTop - camH) / hit.depth)), 0, H);
            vBot = std::clamp(int(std::ceil(cy + fy * camH / hit.depth)), 0, H);
        }
        for (int v = 0; v < vTop; ++v) // ceiling: plain, darker far away
            col[v] = clampGrey(150.0 + 60.0 * std::min(1.0, (cy - v) / cy));
        for (int v = std::max(vBot, int(cy) + 1); v < H; ++v) {
            // Floor tiles of 0.5 m with grout lines.
            const double z = camH * row_depth_[size_t(v)];
            const Eigen::Vector2d p = cam + z * d;
            const double tx = p.x() * 2.0, ty = p.y() * 2.0;
            const double ix = std::floor(tx), iy = std::floor(ty);
            const bool grout = tx - ix < 0.03 || ty - iy < 0.03;
            col[v] = grout ? 85 : std::uint8_t(112 + (hash2(int(ix), int(iy)) & 15));
        }
        if (hit.wall < 0 || vTop >= vBot)
            continue;
        const double shade = wall_shade_[size_t(hit.wall)];
        // Paint grain: a slow variation along the wall.
        const double base =
            shade * (165.0 + 6.0 * std::sin(hit.s * 5.1) + 3.0 * std::sin(hit.s * 23.0 + 1.3));
        const double hPerRow = hit.depth / fy;
        for (int v = vTop; v < vBot; ++v) {
            const double h = camH - (v - cy) * hPerRow;
            col[v] = h < 0.08 ? std::uint8_t(shade * 80.0) : clampGrey(base);
        }
        if (!distractors)
            continue;
        for (const WallPatch& p : patches_[size_t(hit.wall)]) {
            if (hit.s < p.s0 || hit.s >= p.s1)
                continue;
            const int v0 = std::clamp(int(std::ceil(cy - (p.h1 - camH) / hPerRow)), vTop, vBot);
            const int v1 = std::clamp(int(std::ceil(cy - (p.h0 - camH) / hPerRow)), vTop, vBot);
            const std::uint8_t g = std::uint8_t(shade * p.grey);
            for (int v = v0; v < v1; ++v)
                col[v] = g;
        }
    }
}

const HeadView& HeadCameraRenderer::render(const Pose2& body_in_world, double head_yaw,
                                           const HeadViewOptions& options, std::uint32_t seed) {
    const double phi = body_in_world.theta + head_yaw;
    const Eigen::Vector2d cam = body_in_world.t;
    const Eigen::Vector2d fwd(std::cos(phi), std::sin(phi)), right(std::sin(phi), -std::cos(phi));
    castColumns(cam, fwd, right);
    shadeScene(cam, fwd, right, options.distractors);
    cv::transpose(transposed_, view_.image);
    view_.codes.clear();

    const Eigen::Isometry3d worldFromCamera =
        lift(body_in_world) * bodyFromCamera(head_yaw, spec_.height_m);
    const Eigen::Isometry3d cameraFromWorld = worldFromCamera.inverse();
    for (const WorldCode& wc : world_.codes) {
        const Eigen::Isometry3d worldFromCode = bodyFromCode(Pose2(wc.x, wc.y, wc.yaw), wc.z);
        const Eigen::Isometry3d cameraFromCode = cameraFromWorld * worldFromCode;
        const Eigen::Vector3d t = cameraFromCode.translation();
        // In front, and the printed face turned toward the camera.
        if (t.z() < 0.05 || cameraFromCode.linear().col(2).dot(-t) <= 0.0)
            continue;
        // Outside the field of view (with the paper's margin): skip before any drawing work.
        const double half = 0.5 * wc.size * (1.0 + 2.0 * options.quiet_modules / kSymbolSide);
        const double u = camera_.fx * t.x() / t.z() + camera_.cx;
        const double v = camera_.fy * t.y() / t.z() + camera_.cy;
        const double reach = camera_.fx * 1.5 * half / t.z();
        if (u < -reach || u > spec_.width + reach || v < -reach || v > spec_.height + reach)
            continue;
        // Symbol pixels about as large as on screen: enough detail, little warp work.
        const double modulePx = camera_.fx * wc.size / kSymbolSide / t.z();
        const int texModule = std::clamp(int(std::ceil(modulePx)), 2, 12);
        const cv::Mat& symbol = symbolImage(wc.label, texModule);
        const cv::Matx33d h = codeHomography(symbol.size(), wc.size, cameraFromCode, camera_);
        CodeInView truth;
        truth.label = wc.label;
        truth.corners = symbolCorners(symbol.size(), h);
        truth.camera_from_code = cameraFromCode;
        truth.distance_m = t.norm();
        // Columns where a wall stands in front of the code's plane hide it.
        const Eigen::Vector2d p(wc.x, wc.y), n(std::cos(wc.yaw), std::sin(wc.yaw));
        int uMin = spec_.width, uMax = -1;
        for (const auto& c : truth.corners) {
            uMin = std::min(uMin, int(std::floor(c.x())));
            uMax = std::max(uMax, int(std::ceil(c.x())));
        }
        const int pad = int(std::ceil(modulePx * options.quiet_modules)) + 2;
        bool anyVisible = false, symbolVisible = true;
        for (int x = std::max(0, uMin - pad); x <= std::min(spec_.width - 1, uMax + pad); ++x) {
            const Eigen::Vector2d d = fwd + ((x - camera_.cx) / camera_.fx) * right;
            const double nd = n.dot(d);
            const double depth = std::abs(nd) > 1e-9 ? n.dot(p - cam) / nd : 1e9;
            const bool vis = depth <= hits_[size_t(x)].depth + kOcclusionSlack;
            visible_[size_t(x)] = vis ? 1 : 0;
            anyVisible = anyVisible || vis;
            if (x >= uMin && x <= uMax)
                symbolVisible = symbolVisible && vis;
        }
        bool inside = true;
        for (const auto& c : truth.corners)
            inside = inside && c.x() >= 0 && c.y() >= 0 && c.x() <= spec_.width - 1 &&
                     c.y() <= spec_.height - 1;
        if (!anyVisible)
            continue;
        const cv::Rect painted = drawSymbol(view_.image, symbol, options.quiet_modules * texModule,
                                            h, options.ink, options.paper, &visible_);
        std::fill(visible_.begin(), visible_.end(), std::uint8_t(1));
        if (painted.empty())
            continue;
        truth.complete = inside && symbolVisible;
        view_.codes.push_back(std::move(truth));
    }

    // Optics, then light, then the sensor.
    if (options.blur_sigma > 0)
        cv::GaussianBlur(view_.image, blurred_, cv::Size(), options.blur_sigma);
    else
        view_.image.copyTo(blurred_);
    std::mt19937 rng(seed);
    const double dir = std::uniform_real_distribution<double>(-kPi, kPi)(rng);
    const size_t offset = std::uniform_int_distribution<size_t>(0, noise_.size() / 2)(rng);
    const double gx = options.light_gradient * 0.5 * std::cos(dir);
    const double gy = options.light_gradient * 0.5 * std::sin(dir);
    const float noiseScale = float(options.noise_sd / 32.0);
    const float vig = float(options.vignetting);
    std::vector<float> colGain(size_t(spec_.width));
    for (int u = 0; u < spec_.width; ++u)
        colGain[size_t(u)] = float(gx * (u - camera_.cx) / camera_.cx);
    for (int v = 0; v < spec_.height; ++v) {
        const std::uint8_t* src = blurred_.ptr<std::uint8_t>(v);
        std::uint8_t* dst = view_.image.ptr<std::uint8_t>(v);
        const size_t row = size_t(v) * size_t(spec_.width);
        const float rowGain = float(1.0 + gy * (v - camera_.cy) / camera_.cy);
        const std::int8_t* noise = noise_.data() + offset + row;
        const float* vg = vignette_.data() + row;
        for (int u = 0; u < spec_.width; ++u) {
            const float gain = (rowGain + colGain[size_t(u)]) * (1.0f - vig * vg[u]);
            const float val = float(src[u]) * gain + noiseScale * float(noise[u]);
            dst[u] = std::uint8_t(std::clamp(val + 0.5f, 0.0f, 255.0f));
        }
    }
    return view_;
}

HeadView renderHeadView(const World& world, const Pose2& body_in_world, double head_yaw,
                        const HeadCameraSpec& spec, const HeadViewOptions& options,
                        std::uint32_t seed) {
    HeadCameraRenderer renderer(world, spec);
    HeadView view = renderer.render(body_in_world, head_yaw, options, seed);
    view.image = view.image.clone();
    return view;
}

} // namespace waymark
