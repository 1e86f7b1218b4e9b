#pragma once

#include "markers/marker_map.hpp"

#include <optional>
#include <string>
#include <vector>

namespace waymark {

// A code the robot sees now: its label and planar pose in the body frame (planarCodeInBody).
struct CodeInBody {
    std::string label;
    Pose2 pose;
};

// A robot pose from one code (paper §III-C).
struct MarkerFix {
    Pose2 pose;        // the robot's body frame in the global map
    std::string label; // the code used
    double distance_m; // robot to code
    double view_angle; // between the code's face normal and the code-to-robot direction (rad)
};

// Returns the robot's pose in the map from one code: its planar pose in the body frame and
// its mapped pose (map_from_body = map_from_code * body_from_code^-1).
Pose2 robotPoseFromCode(const Pose2& code_in_body, const Pose2& code_in_map);

// Returns how unreliable a code seen at `distance_m` and `view_angle` is (lower is better):
// distance over the cosine of the view angle, so a code seen obliquely counts as farther.
// Infinite for a code seen from behind or edge-on.
double codeViewCost(double distance_m, double view_angle);

// How far one image's code measurement is from the truth (standard deviations): position
// noise grows with distance, faster along the line of sight than across it; the face yaw is
// the least certain part, most of all for a face seen head-on from afar (where it flips).
struct FixNoise {
    double position_sd_m = 0.01;
    double range_sd_per_m = 0.03;
    double lateral_sd_per_m = 0.01;
    double angle_sd_rad = 0.06;
    double frontal_angle_sd_rad = 0.3; // more per metre beyond frontal_from_m (at most 1.5 m)
    double frontal_from_m = 1.5;
    double frontal_view_rad = 0.15; // fading as the view turns from head-on (e-fold)
    double face_outlier_sd = 3.0;   // a face misfit this many sd off weighs half (Cauchy)
};

// Returns the robot pose that best explains every mapped code of one image (weighted least
// squares over their positions and face yaws, Gauss-Newton from `start`); `start` itself
// when fewer than two codes are usable.
Pose2 refinePoseFromCodes(const GlobalMap& map, const std::vector<CodeInBody>& seen,
                          const Pose2& start, const FixNoise& noise = {});

// Returns the robot pose from the most reliable seen code that the map holds (lowest
// codeViewCost), refined (with `refine`) by every other mapped code of the image
// (refinePoseFromCodes), or nothing when none of them is mapped or all are seen from behind.
std::optional<MarkerFix> localizeFromCodes(const GlobalMap& map,
                                           const std::vector<CodeInBody>& seen, bool refine = true);

// Returns the fix `fix` would be with its code's face read as its mirror twin (the other
// solution of a small code's planar pose, turned by twice the view angle about the line of
// sight), refined as localizeFromCodes does; nothing when that code is not among `seen`.
std::optional<MarkerFix> mirroredFix(const GlobalMap& map, const std::vector<CodeInBody>& seen,
                                     const MarkerFix& fix, bool refine = true);

} // namespace waymark
