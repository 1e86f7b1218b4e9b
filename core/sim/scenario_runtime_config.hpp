#pragma once

#include "robot/robot_runtime.hpp"
#include "sim/scenario.hpp"

namespace waymark {

// Returns the runtime configuration of a simulated robot for `scenario`: its seed and drive
// speed, and for a markers scenario the humanoid's move length, head yaw limit, images per
// code, code size, image processing time and head-image detector (what a real robot's configuration
// file holds).
RuntimeConfig runtimeConfigFor(const Scenario& scenario);

} // namespace waymark
