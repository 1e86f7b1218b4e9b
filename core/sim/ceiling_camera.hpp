#pragma once

#include "camera/camera_model.hpp"
#include "geometry/pose2.hpp"
#include "sim/world.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// The upward camera's optics and sensor, as the simulator renders them.
struct CeilingCameraSpec {
    CameraIntrinsics intrinsics;
    double mount_height = 0.40;  // camera above the floor, metres
    double exposure = 1.0;       // gain on scene brightness
    double ceiling_level = 60.0; // grey level of the lit ceiling at exposure 1
    double light_level = 245.0;  // grey level of a tube at exposure 1 (the sensor saturates)
    double noise_sd = 4.0;       // sensor noise, grey levels
    double vignetting = 0.35;    // brightness lost at the image corners, fraction
    double blur_sigma = 0.8;     // optics blur, pixels
    bool glare = true;           // render sunlit windows of the world
};

// A world light as the camera sees it: its ideal (undistorted) image and whether it is whole.
struct VisibleLight {
    std::string id;
    Eigen::Vector2d centre_px; // undistorted pixel position of the tube's centre
    double angle_image = 0.0;  // tube direction in image axes, modulo pi
    bool inside = false;       // all four corners fall inside the image after distortion
};

// Renders what an upward camera on the robot sees of the world's ceiling lights, with lens
// distortion, exposure, noise, vignetting and window glare. Deterministic for a given seed.
class CeilingCamera {
  public:
    CeilingCamera(CeilingCameraSpec spec, unsigned seed);

    // Returns the 8-bit grey image seen from the robot pose `truePose` in `world`.
    cv::Mat render(const World& world, const Pose2& truePose);

    // Returns the world lights whose centre projects within the frame, for evaluation.
    std::vector<VisibleLight> visibleLights(const World& world, const Pose2& truePose) const;

    // Returns the metres-per-pixel ratio at the ceiling for this world (ground truth).
    double trueMetresPerPixel(const World& world) const;

    const CeilingCameraSpec& spec() const { return spec_; }

  private:
    CeilingCameraSpec spec_;
    cv::RNG rng_;
    cv::Mat mapX_, mapY_, vignette_;
    cv::Mat ideal_, blob_, coverage_, coverageF_, distorted_, noise_; // reused frame buffers
};

} // namespace waymark
