#pragma once

#include "studio_metatypes.hpp"

#include <QMetaType>
#include <QWidget>

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>

class QCheckBox;
class QComboBox;

class QLabel;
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
    // The id of the last uploaded mission once read back and verified (empty before, or when
    // the robot stored something else).
    QString missionId() const { return missionId_; }
    void setEndpoint(const QString& host, quint16 port);
    // Connects to the robot at host:port as its controller (ending the link to another first):
    // what the Robots dock's "Drive this robot" asks. A non-empty `token` replaces the token
    // field's.
    void connectTo(const QString& host, quint16 port, bool tls, const QString& token = {});

    // Uploads a markers mission to `destination` in global map `globalMapId`; on success the
    // console's Start starts it.
    void uploadMarkerMission(int globalMapId, const Eigen::Vector2d& destination);
    // Uploads a topological mission on map `mapId` to `distance` m from node `node` toward
    // node `toward` (labels the robot knows) and, once the read-back verifies it, starts it.
    void uploadTopoMission(const QString& mapId, const QString& node, const QString& toward,
                           double distance);

  signals:
    void message(const QString& text);
    // Something the operator must not miss (a mission the robot did not store as sent).
    void error(const QString& text);
    // A marker map fetched after markers learning (map.get's marker_map).
    void markerMapReceived(const waymark::MarkerMap& map);
    // A topological map fetched after topological learning (map.get's topo_map) and its id.
    void topoMapReceived(const waymark::TopoMap& map, const QString& mapId);

  protected:
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void focusOutEvent(QFocusEvent* event) override;

  private:
    // Asks whether to trust a TLS robot the known-robots list does not hold (a modal box).
    bool askTrust(const QString& address, const QString& fingerprint);
    void updateEnabled();
    void sendTeleop();
    void stopTeleop();
    void uploadMission();
    // Canonical text of a mission file object (the format's parser, then its writer).
    using Canonical = std::function<std::string(const nlohmann::ordered_json&)>;
    // Uploads mission `text`, then reads it back (mission.get) and compares both canonically;
    // only a verified mission becomes missionId() (the one Start starts).
    void upload(const std::string& text, const Canonical& canonical);
    void readBack(const QString& id, const std::string& sent, const Canonical& canonical,
                  quint64 seq);
    void setReadBack(const QString& text, const QString& colour);
    void setPoseToStart();

    RobotLink* link_;
    ProjectDocument* doc_;
    QLineEdit* host_;
    QSpinBox* port_;
    QLineEdit* token_;
    QCheckBox* tls_; // connect with TLS, pinning the robot's certificate
    QLineEdit* crossing_;
    QComboBox* modality_;  // what "Start learning" learns: lights, markers or topo
    QCheckBox* autoLearn_; // markers: the robot chooses its observation points (mode "auto")
    QPushButton *connect_, *disconnect_, *learnStart_, *learnStop_, *mark_, *setPose_, *upload_,
        *start_, *pause_, *resume_, *abort_;
    QTimer* teleopTimer_;
    double v_ = 0.0, w_ = 0.0;
    QString missionId_; // the last uploaded mission the robot verifiably holds
    QLabel* readBack_;
    quint64 uploadSeq_ = 0;             // the latest upload: older replies are ignored
    quint64 startWhenVerified_ = 0;     // the upload to start once verified (0: none)
    std::optional<double> lastHeading_; // the robot's heading estimate from telemetry
};

} // namespace waymark::studio
