#pragma once
// A fixture for check_layers.py: a lower layer reaching up into the simulator.
#include "lights/robot_map.hpp"
#include "sim/world.hpp"
