#include "state_names.hpp"

#include <QCoreApplication>

namespace waymark::studio {

QString robotStateName(protocol::RobotState state) {
    using protocol::RobotState;
    switch (state) {
    case RobotState::Idle:
        return QCoreApplication::translate("RobotStates", "idle");
    case RobotState::Learning:
        return QCoreApplication::translate("RobotStates", "learning");
    case RobotState::Navigating:
        return QCoreApplication::translate("RobotStates", "navigating");
    case RobotState::Paused:
        return QCoreApplication::translate("RobotStates", "paused");
    case RobotState::Stopped:
        return QCoreApplication::translate("RobotStates", "stopped");
    }
    return {};
}

QString missionStateName(protocol::MissionState state) {
    using protocol::MissionState;
    switch (state) {
    case MissionState::Running:
        return QCoreApplication::translate("MissionStates", "running");
    case MissionState::Done:
        return QCoreApplication::translate("MissionStates", "done");
    case MissionState::Aborted:
        return QCoreApplication::translate("MissionStates", "aborted");
    case MissionState::Failed:
        return QCoreApplication::translate("MissionStates", "failed");
    }
    return {};
}

} // namespace waymark::studio
