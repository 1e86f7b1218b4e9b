#pragma once
// A fixture for check_layers.py: a lower layer reaching up into the simulator, by name from
// core's root, in brackets and relative to itself. Its line numbers are in the test's expected
// output: keep clang-format away.
// clang-format off
#include "sim/world.hpp"
#include "lights/robot_map.hpp"
#include <sim/world.hpp>
#include "../sim/world.hpp"
#include <opencv2/core.hpp>
// clang-format on
