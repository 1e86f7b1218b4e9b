#pragma once

#include "lights/robot_map.hpp"
#include "lights/user_map.hpp"

namespace waymark {

// Weights of the least-squares user map: standard deviations of the odometry per sqrt(metre)
// and of a light record's pose. Only their ratios matter; the defaults fit a wheeled base of
// 1 % odometry noise and a ceiling camera that places a tube within a few centimetres.
struct LeastSquaresParams {
    double heading_per_sqrt_m = 0.05;  // rad: heading random walk of the odometry
    double position_per_sqrt_m = 0.05; // m: position random walk once headings are corrected
    double turn_equivalent_m = 0.2;    // m of travel one radian of turning in place counts for
    double light_heading = 0.02;       // rad: a record's tube orientation
    double light_position = 0.05;      // m: a record's position
};

// Returns the user map with its geometry re-estimated by least squares over every loop
// constraint at once: the headings first (each odometry step's turn against the tube
// orientations of the records merged into one light, modulo pi as `closed` resolved it), then
// the positions (each odometry step rotated by its heading correction against the records of
// one light coinciding). Both steps are linear and solved with Eigen's sparse Cholesky.
// `closed` is the eq. 1-2 user map of `robot`: its light groups and half-turn phases are kept,
// only the trajectory and the light poses change. Throws std::invalid_argument when `closed`
// does not belong to `robot`.
UserMap leastSquaresUserMap(const RobotMap& robot, const UserMap& closed,
                            const LeastSquaresParams& params = {});

} // namespace waymark
