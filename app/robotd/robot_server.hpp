#pragma once

#include "daemon_options.hpp"
#include "robot/robot_runtime.hpp"
#include "state_store.hpp"
#include "tls_server.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <memory>
#include <string>

namespace waymark::robotd {

class ClientSession;

// The daemon: a QTcpServer whose sessions speak docs/protocol.md to one RobotRuntime, which a
// timer steps on the (possibly sped-up) robot clock. One controller at a time; any number of
// observers; events go to every session that said hello.
class RobotServer : public QObject {
    Q_OBJECT
  public:
    // `state` keeps the map and missions across restarts (a disabled store keeps nothing).
    RobotServer(std::unique_ptr<RobotRuntime> runtime, DaemonOptions options,
                StateStore state = StateStore(), QObject* parent = nullptr);
    ~RobotServer() override;

    // Starts listening; false with `error` set when the address cannot be bound.
    bool listen(QString& error);
    quint16 port() const { return server_.serverPort(); }

    RobotRuntime& runtime() { return *runtime_; }
    const DaemonOptions& options() const { return options_; }
    // The session holding the controller role, or nullptr.
    ClientSession* controller() const { return controller_; }
    // Claims the controller role for `session`; false when another session holds it.
    bool claimController(ClientSession* session);
    // Whether another observer may join: observers take at most max_clients - 1 slots.
    bool observerSlotFree() const;
    // Forwards runtime events to every session.
    void broadcast(const std::string& frame);
    // Writes a log line on stderr.
    void log(const QString& line) const;
    // Writes the robot's kept state when it changed (before a reply says it is done).
    void keepState();

  private:
    void onNewConnection();
    void onSessionClosed(ClientSession* session);
    void step();

    std::unique_ptr<RobotRuntime> runtime_;
    DaemonOptions options_;
    TlsServer server_;
    QTimer timer_;
    QElapsedTimer clock_;
    double budget_ = 0.0;
    qint64 lastMs_ = 0;
    QList<ClientSession*> sessions_;
    ClientSession* controller_ = nullptr;
    StateStore state_;
    QString stateError_;          // the last write error logged, so a full disk logs once
    double truthTrimmedAt_ = 0.0; // robot time of the last trim of the simulator's truth
};

} // namespace waymark::robotd
