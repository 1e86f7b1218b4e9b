#pragma once

#include "markers/marker_map.hpp"
#include "sim/camera_model.hpp"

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
    // code's estimate much more, so this catches far codes the pixel index lets through.
    double max_position_sd_m = 0.05;
    double same_yaw_tolerance = 1e-3; // head yaws closer than this (rad) form one group
};

// The averaged code, or why it was rejected (then `code` is empty).
struct AveragedCode {
    std::optional<MappedCode> code;
    std::string rejection;      // empty when accepted
    double position_sd_m = 0.0; // RMS distance of the per-image positions to their mean
    int pose_failures = 0;      // images whose PnP failed (left out)
};

// Returns the RMS deviation (px) of each corner from the mean of that corner over the samples
// taken at the same head yaw (images from different yaws see the code elsewhere in the image,
// so they are not compared); nothing when no head yaw has two samples.
std::optional<double> cornerSpreadPx(const std::vector<CodeSample>& samples,
                                     double same_yaw_tolerance = 1e-3);

// Returns the code's planar pose in the body frame averaged over the samples (mean position,
// circular mean of the face yaw) with its confidence index, or the reason it is rejected
// (too few samples, corner spread or position spread over the limits).
AveragedCode averageCodeSamples(const std::string& label, const std::vector<CodeSample>& samples,
                                double size_m, double height_m, const CameraIntrinsics& camera,
                                double camera_height, const CodeAveragingParams& params = {});

} // namespace waymark
