#pragma once

#include "markers/marker_map.hpp"

#include <QMetaType>
#include <QWidget>

#include <optional>

class QComboBox;

Q_DECLARE_METATYPE(waymark::MarkerMap)

class QLineEdit;
class QPushButton;
class QSpinBox;
class QTimer;

namespace waymark::studio {

class ProjectDocument;
class RobotLink;

// The robot console dock: connection (host, port, token), learning (start, stop, mark
// crossing, teleop with the arrow keys while it has the focus) and the mission (set the pose to
// the route's start, upload, start, pause, resume, abort).
class RobotConsole : public QWidget {
    Q_OBJECT
  public:
    RobotConsole(RobotLink* link, ProjectDocument* doc, QWidget* parent = nullptr);
    // The id the robot gave the last uploaded mission (empty when none).
    QString missionId() const { return missionId_; }
    void setEndpoint(const QString& host, quint16 port);

    // Uploads a markers mission to `destination` in global map `globalMapId`; on success the
    // console's Start starts it.
    void uploadMarkerMission(int globalMapId, const Eigen::Vector2d& destination);

  signals:
    void message(const QString& text);
    // A marker map fetched after markers learning (map.get's marker_map).
    void markerMapReceived(const waymark::MarkerMap& map);

  protected:
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void focusOutEvent(QFocusEvent* event) override;

  private:
    void updateEnabled();
    void sendTeleop();
    void stopTeleop();
    void uploadMission();
    void setPoseToStart();

    RobotLink* link_;
    ProjectDocument* doc_;
    QLineEdit* host_;
    QSpinBox* port_;
    QLineEdit* token_;
    QLineEdit* crossing_;
    QComboBox* modality_; // what "Start learning" learns: lights or markers
    QPushButton *connect_, *disconnect_, *learnStart_, *learnStop_, *mark_, *setPose_, *upload_,
        *start_, *pause_, *resume_, *abort_;
    QTimer* teleopTimer_;
    double v_ = 0.0, w_ = 0.0;
    QString missionId_;
    std::optional<double> lastHeading_; // the robot's heading estimate from telemetry
};

} // namespace waymark::studio
