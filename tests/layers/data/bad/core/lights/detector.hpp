#pragma once
// A fixture for check_layers.py: a lower layer reaching up into the simulator. Its line
// numbers are in the test's expected output: keep clang-format away.
// clang-format off
#include "sim/world.hpp"
#include "lights/robot_map.hpp"
// clang-format on
