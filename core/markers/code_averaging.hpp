#pragma once

#include "camera/camera_model.hpp"
#include "markers/marker_map.hpp"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace waymark {

// One image of a code taken at an observation point: its corners (DetectedCode order) and the
// head yaw the image was taken at.
struct CodeSample {
    std::array<Eigen::Vector2d, 4> corners;
    double head_yaw = 0.0;
};

struct CodeAveragingParams {
    int min_samples = 5; // the paper averages 15; fewer than this is not trusted
    // The confidence index (paper §III-B): RMS corner deviation, in pixels, from the mean corner
    // of the images taken at the same head yaw. Far codes (> 2 m) jitter more.
    double max_corner_sd_px = 1.5;
    // Spread of the per-image code positions (metres): the same pixel jitter moves a far
    // code's estimate with the square of its distance (measured with 0.5 px corner noise on an
    // 8 cm code: 3 mm at 1 m, 37 mm at 3.5 m), so this catches far codes the pixel index lets
    // through; 2 cm is reached near 2.4 m.
    double max_position_sd_m = 0.02;
    double same_yaw_tolerance = 1e-3; // head yaws closer than this (rad) form one group
    // Per-image face yaws farther than this from the medoid yaw are left out of the yaw mean
    // (mirror solutions of the planar pose).
    double yaw_outlier_rad = 0.25;
    // Codes read well beyond the detector's proven range or angle (visibilityForCodeSize, times
    // this margin) are not mapped: such a read can pass the spread checks (its images agree) yet
    // sit centimetres off, with a face yaw off by degrees that a join through it turns into
    // decimetres. Just beyond, a read still links points (the adjustment weighs it by
    // distance); 0: no limit.
    double proven_view_margin = 1.2;
    // The pose is fitted to all images' corners at once (fitCodeOverImages), from the averaged
    // one and from its mirror; false: the per-image average.
    bool fit_over_images = true;
};

// The averaged code, or why it was rejected (then `code` is empty).
struct AveragedCode {
    std::optional<MappedCode> code;
    std::string rejection;      // empty when accepted
    double position_sd_m = 0.0; // RMS distance of the per-image positions to their mean
    int pose_failures = 0;      // images whose PnP failed (left out)
    int yaw_outliers = 0;       // images left out of the yaw mean
};

// Returns the RMS deviation (px) of each corner from the mean of that corner over the samples
// taken at the same head yaw (images from different yaws see the code elsewhere in the image,
// so they are not compared); nothing when no head yaw has two samples.
std::optional<double> cornerSpreadPx(const std::vector<CodeSample>& samples,
                                     double same_yaw_tolerance = 1e-3);

// Returns the code's planar pose in the body frame averaged over the samples (mean position,
// circular mean of the face yaw without outliers) with its confidence index, or the reason it is
// rejected (too few samples, beyond the proven view, corner spread or position spread over the
// limits).
AveragedCode averageCodeSamples(const std::string& label, const std::vector<CodeSample>& samples,
                                double size_m, double height_m, const CameraIntrinsics& camera,
                                double camera_height, const CodeAveragingParams& params = {});

} // namespace waymark
