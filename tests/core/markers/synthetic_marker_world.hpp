#pragma once

#include "camera/camera_model.hpp"
#include "markers/marker_localization.hpp"
#include "markers/marker_map.hpp"

#include <string>
#include <vector>

namespace waymark::testing {

// A code of a synthetic world: planar pose (face yaw), height and size.
struct WorldCode {
    std::string label;
    Pose2 pose;
    double height = 0.55;
    double size = 0.08;
};

// The paper's head camera: 1280x960, 60.9 x 47.6 degrees, no distortion.
CameraIntrinsics pinholeHeadCamera();

// Returns whether a code faces `from` within `max_view_angle` and lies within `max_distance`.
bool codeVisibleFrom(const WorldCode& code, const Eigen::Vector2d& from, double max_distance,
                     double max_view_angle);

// Returns the noise-free local map a robot standing at `point` would learn: every visible code
// in its body frame.
LocalMap localMapFromWorld(const std::string& name, const Pose2& point,
                           const std::vector<WorldCode>& codes, double max_distance = 2.5,
                           double max_view_angle = 1.2);

// Returns the codes a head camera at `head_yaw` on a robot at `robot` sees: visible (as above)
// and inside the horizontal field of view `hfov`, as planar poses in the body frame.
std::vector<CodeInBody> codesSeen(const Pose2& robot, double head_yaw,
                                  const std::vector<WorldCode>& codes, double hfov,
                                  double max_distance, double max_view_angle);

// The paper's corridor (6 m x 2.2 m along +x from x = 0): 7 codes at 0.55 m on both walls and
// at its end, and observation points on the centre line.
std::vector<WorldCode> corridorCodes();

// A mapped 8 cm code `label` at (x, y) whose face looks toward `face` (15 samples).
MappedCode mappedCode(const std::string& label, double x, double y, double face);
std::vector<std::pair<std::string, Pose2>> corridorPoints();

} // namespace waymark::testing
