#pragma once

#include "lights/robot_map.hpp"
#include "protocol/messages.hpp"
#include "studio_metatypes.hpp"

#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

class QProcess;
class QTemporaryDir;
class QTimer;

namespace waymark::studio {

class RobotLink;

// `waymark --demo`: starts a simulated robot (waymarkd --sim) as a child process on a free
// loopback port, connects the link, drives the scenario's learning tour and fetches the learned
// robot map; on a topological scenario it lets the robot explore instead and fetches the
// topological map. The daemon is killed when the session is destroyed.
class DemoSession : public QObject {
    Q_OBJECT
  public:
    DemoSession(RobotLink* link, QObject* parent = nullptr);
    ~DemoSession() override;

    // Returns the waymarkd to run: $WAYMARKD if set; else next to this executable
    // (<dir>/waymarkd, then the build tree's <dir>/../robotd/waymarkd); else "waymarkd" on PATH.
    // Empty when none is found.
    static QString findDaemon();
    // Returns the directory of the bundled resources (worlds, scenarios): $WAYMARK_RESOURCE_DIR,
    // else <bin>/../share/waymark when installed there, else the source tree's resources/.
    static QString resourceDir();

    // Starts the daemon on `scenarioPath` and runs the learning; false with `error` when it
    // cannot start. `speed` is the simulation speed-up.
    bool start(const QString& scenarioPath, double speed, QString* error);
    const RobotMap& robotMap() const { return map_; }
    // True when the scenario is topological (the session ends with topoMapLearned).
    bool topological() const { return topo_; }
    quint16 port() const { return port_; }

  signals:
    void progress(int percent, const QString& text);
    void mapLearned();
    void topoMapLearned(const TopoMap& map, const QString& mapId);
    void failed(const QString& message);

  private:
    void onConnected();
    void fail(const QString& message);
    void pollPortFile();
    // Stops learning (progress `text`), fetches the map and hands the reply to `use`; a refusal
    // or an exception from `use` fails the session.
    void stopAndFetch(const QString& text,
                      const std::function<void(const protocol::MapGetReply&)>& use);
    void fetchTopoMap();

    RobotLink* link_;
    QProcess* process_ = nullptr;
    QTemporaryDir* tmp_ = nullptr;
    QTimer* poll_ = nullptr;
    quint16 port_ = 0;
    int attempts_ = 0;
    std::vector<std::string> tour_;
    double tourLength_ = 0.0, driven_ = 0.0;
    bool haveLast_ = false, learning_ = false, finished_ = false;
    bool topo_ = false; // a topological scenario: explore, no tour
    int junctions_ = 0; // reached while exploring
    double lastX_ = 0.0, lastY_ = 0.0;
    RobotMap map_;
};

} // namespace waymark::studio
