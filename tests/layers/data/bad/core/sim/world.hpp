#pragma once
// A fixture for check_layers.py: the simulator may include what is below it, but not Qt.
// clang-format off
#include "lights/detector.hpp"
#include <QString>
// clang-format on
