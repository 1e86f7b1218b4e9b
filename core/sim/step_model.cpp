#include "sim/step_model.hpp"

#include <cmath>

namespace waymark {

double moveDuration(const MoveCommand& cmd, const Gait& gait) {
    double s = 0.0;
    if (gait.turn_speed > 0)
        s += std::abs(cmd.turn) / gait.turn_speed;
    if (gait.walk_speed > 0)
        s += std::abs(cmd.distance) / gait.walk_speed;
    return s;
}

Pose2 applyMove(const Pose2& pose, double turn, double distance) {
    const double heading = wrapAngle(pose.theta + turn);
    return {pose.t + distance * Eigen::Vector2d(std::cos(heading), std::sin(heading)), heading};
}

StepModel::StepModel(const RobotWear& wear, const Gait& gait, std::uint32_t seed)
    : wear_(wear), gait_(gait), rng_(seed) {}

MoveResult StepModel::move(const Pose2& truth, const Pose2& odometry, const MoveCommand& cmd) {
    // Draw both errors on every move, so a robot's noise sequence does not depend on which
    // moves have zero sd.
    std::normal_distribution<double> unit(0.0, 1.0);
    const double headingNoise = unit(rng_), distanceNoise = unit(rng_);
    const double turn = cmd.turn + wear_.heading_bias + wear_.heading_sd * headingNoise;
    const double walked = cmd.distance * (wear_.distance_scale + wear_.distance_sd * distanceNoise);
    MoveResult r;
    r.truth = applyMove(truth, turn, walked);
    r.odometry = applyMove(odometry, cmd.turn, cmd.distance);
    r.duration_s = moveDuration(cmd, gait_);
    return r;
}

} // namespace waymark
