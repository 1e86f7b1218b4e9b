#include "markers/code_visibility.hpp"

#include <cmath>

namespace waymark {

CodeVisibility visibilityForCodeSize(double size_m) {
    CodeVisibility v;
    v.range_m = 2.5 * size_m / 0.08;
    v.min_range_m = 0.3 * size_m / 0.08;
    return v;
}

double codeViewAngle(const Eigen::Vector2d& code_from_viewer, double face_yaw) {
    if (code_from_viewer.squaredNorm() == 0)
        return 0.0;
    return angleDiff(std::atan2(-code_from_viewer.y(), -code_from_viewer.x()), face_yaw);
}

double mirroredFaceYaw(const Eigen::Vector2d& code_from_viewer, double face_yaw) {
    return wrapAngle(face_yaw + 2.0 * codeViewAngle(code_from_viewer, face_yaw));
}

} // namespace waymark
