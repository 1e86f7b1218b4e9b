#pragma once

#include "lights/robot_map.hpp"
#include "sim/world.hpp"

#include <vector>

namespace waymark {

// Sets each map light's `truth` to the world light it was made from: the light's position
// relative to the robot, placed at the robot's true pose, lies within `maxDistance` of it.
// Evaluation only: reads ground truth.
void assignTruth(RobotMap& map, const std::vector<Pose2>& truthRows, const World& world,
                 double maxDistance = 0.5);

} // namespace waymark
