// A fixture for check_seams.py. "lights" in a comment is no offence.
#include "robot/robot_runtime.hpp"
