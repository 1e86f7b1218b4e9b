#pragma once

#include "camera/camera_model.hpp"
#include "geometry/pose2.hpp"
#include "markers/code_encoder.hpp"
#include "sim/corridor_walls.hpp"
#include "sim/wall_raycast.hpp"
#include "sim/world.hpp"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace waymark {

// A humanoid's head camera (the paper's NAO: 1280x960, 60.9 x 47.6 degrees), looking
// horizontally from `height_m` above the floor along the head yaw. Rendered as an ideal pinhole
// (no lens distortion), so intrinsics() is exactly what a perfect calibration would find.
struct HeadCameraSpec {
    int width = 1280, height = 960;
    double hfov_deg = 60.9, vfov_deg = 47.6;
    double height_m = 0.45;

    // Returns the pinhole intrinsics derived from the size and fields of view (no distortion).
    CameraIntrinsics intrinsics() const;
};

// Image effects of one view. Defaults resemble a small robot camera in an office.
struct HeadViewOptions {
    double blur_sigma = 0.8;      // optics and motion, pixels
    double noise_sd = 3.0;        // sensor noise, grey levels
    double light_gradient = 0.25; // brightness change across the image, in a seeded direction
    double vignetting = 0.25;     // brightness lost in the image corners
    bool distractors = true;      // dark squares, text-like blobs and posters on the walls
    int quiet_modules = 2;        // white paper around each printed symbol, in modules
    double ink = 35, paper = 215; // grey levels of printed ink and paper at full light
};

// Ground truth of one code drawn in a view (for tests and evaluation only).
struct CodeInView {
    std::string label;
    std::array<Eigen::Vector2d, 4> corners; // DetectedCode order, pixel centres at integers
    Eigen::Isometry3d camera_from_code = Eigen::Isometry3d::Identity(); // CodePose frames
    double distance_m = 0.0; // camera centre to code centre
    bool complete = false;   // the whole symbol is inside the image and nothing hides any of it
};

struct HeadView {
    cv::Mat image; // 8-bit grey, spec.width x spec.height
    std::vector<CodeInView> codes;
};

// Renders head camera views of one world. Keeps the world's walls, distractors, encoded
// symbols and image buffers between frames, so consecutive renders allocate little.
class HeadCameraRenderer {
  public:
    // Prepares `world` for rendering; `scene_seed` places the wall distractors.
    explicit HeadCameraRenderer(const World& world, const HeadCameraSpec& spec = {},
                                std::uint32_t scene_seed = 1);

    // Returns the view from a body at `body_in_world` with the head turned by `head_yaw`
    // (radians, positive left). The image is reused by the next call: clone it to keep it.
    const HeadView& render(const Pose2& body_in_world, double head_yaw,
                           const HeadViewOptions& options = {}, std::uint32_t seed = 0);

    const HeadCameraSpec& spec() const { return spec_; }
    const std::vector<WallSegment>& walls() const { return walls_; }

  private:
    // An axis-aligned patch on a wall: along-wall interval [s0, s1] and height [h0, h1].
    struct WallPatch {
        double s0, s1, h0, h1;
        std::uint8_t grey;
    };
    void castColumns(const Eigen::Vector2d& cam, const Eigen::Vector2d& fwd,
                     const Eigen::Vector2d& right);
    void shadeScene(const Eigen::Vector2d& cam, const Eigen::Vector2d& fwd,
                    const Eigen::Vector2d& right, bool distractors);
    void placeDistractors(std::uint32_t seed);
    const cv::Mat& symbolImage(const std::string& label, int module_px);

    World world_;
    HeadCameraSpec spec_;
    CameraIntrinsics camera_;
    std::vector<WallSegment> walls_;
    std::vector<double> wall_shade_;
    std::vector<std::vector<WallPatch>> patches_; // per wall, sorted by s0
    std::map<std::string, CodeModules> modules_;
    std::map<std::pair<std::string, int>, cv::Mat> symbols_;
    std::vector<ColumnHit> hits_;
    std::vector<std::uint8_t> visible_;
    std::vector<double> row_depth_; // floor depth of each image row below the horizon
    cv::Mat transposed_;            // the scene rendered column by column (width rows)
    cv::Mat blurred_;
    std::vector<float> vignette_;
    std::vector<std::int8_t> noise_; // unit Gaussian noise * 32, twice the frame size
    HeadView view_;
};

// Returns one view (convenience for single frames: prepares the world every call).
HeadView renderHeadView(const World& world, const Pose2& body_in_world, double head_yaw,
                        const HeadCameraSpec& spec = {}, const HeadViewOptions& options = {},
                        std::uint32_t seed = 0);

} // namespace waymark
