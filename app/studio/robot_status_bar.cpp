#include "robot_status_bar.hpp"

#include "robot_link.hpp"
#include "state_names.hpp"

#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>

#include <cmath>

namespace waymark::studio {

using namespace waymark::protocol;

RobotStatusBar::RobotStatusBar(QStatusBar* bar, RobotLink* link, QObject* parent)
    : QObject(parent), link_(link), connection_(new QLabel(tr("Disconnected"))),
      state_(new QLabel(tr("Robot: —"))), progress_(new QProgressBar) {
    progress_->setRange(0, 100);
    progress_->setMaximumWidth(220);
    progress_->setFormat(tr("Mission %p%"));
    progress_->setValue(0);
    progress_->setObjectName(QStringLiteral("progressBar"));
    progress_->setVisible(false); // shown while a mission runs (or a tour learns)
    bar->addPermanentWidget(connection_);
    bar->addPermanentWidget(state_);
    bar->addPermanentWidget(progress_);

    connect(link_, &RobotLink::stateChanged, this, [this](RobotLink::State s) {
        switch (s) {
        case RobotLink::State::Disconnected:
            connection_->setText(tr("Disconnected"));
            break;
        case RobotLink::State::Connecting:
            connection_->setText(tr("Connecting…"));
            break;
        case RobotLink::State::Connected:
            connection_->setText(link_->peerFingerprint().isEmpty()
                                     ? tr("Connected to %1").arg(link_->serverName())
                                     : tr("Connected to %1 over TLS").arg(link_->serverName()));
            connection_->setToolTip(
                link_->peerFingerprint().isEmpty()
                    ? tr("Plain TCP: not encrypted")
                    : tr("Certificate SHA-256 %1").arg(link_->peerFingerprint()));
            break;
        }
    });
    connect(link_, &RobotLink::missionEventReceived, this, [this](const MissionEvent& e) {
        if (e.state == MissionState::Done)
            progress_->setValue(100);
    });
    connect(link_, &RobotLink::telemetryReceived, this, [this](const TelemetryEvent& e) {
        state_->setText(tr("Robot: %1").arg(robotStateName(e.state)));
        // No mission, no mission progress (a learning tour shows its own).
        progress_->setVisible(e.mission.has_value() || learning_);
        if (e.mission) {
            progress_->setFormat(tr("Mission %p%"));
            progress_->setValue(static_cast<int>(std::lround(100 * e.mission->progress)));
        }
    });
}

void RobotStatusBar::beginLearning() {
    learning_ = true;
    progress_->setFormat(tr("Learning %p%"));
    progress_->setVisible(true);
}

void RobotStatusBar::setLearningProgress(int percent) {
    progress_->setValue(percent);
}

void RobotStatusBar::endLearning() {
    learning_ = false;
    progress_->setVisible(false);
}

} // namespace waymark::studio
