#pragma once

#include "geometry/pose2.hpp"
#include "lights/robot_map.hpp"
#include "sim/world.hpp"

#include <optional>

namespace waymark {

// How far the robot is from where its estimate puts it, measured where it matters: against
// the map near the robot. The robot-map frame is distorted by the learning drive's drift, so
// the estimate cannot be compared with the world pose directly; instead the estimate is
// carried into the world through the record nearest to it and that record's world light
// (the rigid transform taking the record onto the light, the half-turn ambiguity of a tube
// resolved by the robot's heading), and the result is compared with the true pose.
// Returns nothing when no record of `map` has a world light (`truth`) found in `world`.
// `through`, when given and known to the world, is the record used instead of the nearest:
// near a light driven several times the nearest record may be another pass's, whose chart
// differs by that pass's drift. Evaluation code: simulation only.
std::optional<double> localPoseError(const Pose2& estimate, const Pose2& truth, const RobotMap& map,
                                     const World& world, const RobotMapLight* through = nullptr);

} // namespace waymark
