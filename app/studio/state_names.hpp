#pragma once

#include "protocol/messages.hpp"

#include <QString>

namespace waymark::studio {

// Returns the robot state as the operator reads it, translated ("idle" -> "à l'arrêt").
QString robotStateName(protocol::RobotState state);

// Returns the mission state as the operator reads it, translated.
QString missionStateName(protocol::MissionState state);

} // namespace waymark::studio
