#pragma once
// A fixture for check_layers.py: the simulator may include what is below it.
#include "lights/detector.hpp"
#include <QString>
