#include "robot_server.hpp"

#include "client_session.hpp"
#include "protocol/error_codes.hpp"
#include "protocol/messages.hpp"

#include <QDateTime>
#include <QElapsedTimer>
#include <QFile>
#include <QTcpSocket>

#include <algorithm>
#include <cstdio>

namespace waymark::robotd {

RobotServer::RobotServer(std::unique_ptr<RobotRuntime> runtime, DaemonOptions options,
                         StateStore state, QObject* parent)
    : QObject(parent), runtime_(std::move(runtime)), options_(std::move(options)),
      server_(options_.tlsConfig), state_(std::move(state)) {
    connect(&server_, &QTcpServer::newConnection, this, &RobotServer::onNewConnection);
    connect(&timer_, &QTimer::timeout, this, &RobotServer::step);
}

RobotServer::~RobotServer() = default;

bool RobotServer::listen(QString& error) {
    if (!server_.listen(options_.address, options_.port)) {
        error = "cannot listen on " + options_.address.toString() + ":" +
                QString::number(options_.port) + ": " + server_.errorString();
        return false;
    }
    if (!options_.portFile.isEmpty()) {
        QFile f(options_.portFile);
        if (f.open(QIODevice::WriteOnly | QIODevice::Truncate))
            f.write(QByteArray::number(port()) + "\n");
    }
    log("listening on " + options_.address.toString() + ":" + QString::number(port()) +
        (options_.token.isEmpty() ? " (no token)" : " (token required)") +
        (options_.tls
             ? ", TLS, certificate SHA-256 " + QString::fromStdString(options_.tls->fingerprint)
             : QString(", plain TCP")) +
        ", speed x" + QString::number(options_.speed));
    clock_.start();
    lastMs_ = 0;
    timer_.start(20);
    return true;
}

void RobotServer::log(const QString& line) const {
    const QString stamp = QDateTime::currentDateTime().toString("hh:mm:ss.zzz");
    std::fprintf(stderr, "waymarkd %s %s\n", qPrintable(stamp), qPrintable(line));
    std::fflush(stderr);
}

void RobotServer::keepState() {
    const QString error = state_.keep(*runtime_);
    if (error != stateError_ && !error.isEmpty())
        log(error);
    stateError_ = error;
}

bool RobotServer::claimController(ClientSession* session) {
    if (controller_ && controller_ != session)
        return false;
    controller_ = session;
    return true;
}

bool RobotServer::observerSlotFree() const {
    const auto observers = std::count_if(sessions_.begin(), sessions_.end(),
                                         [](const ClientSession* s) { return s->observer(); });
    return observers < options_.maxClients - 1;
}

void RobotServer::broadcast(const std::string& frame) {
    // A copy: sending may drop a slow observer, which leaves sessions_ at once.
    const QList<ClientSession*> sessions = sessions_;
    for (ClientSession* s : sessions)
        if (s->greeted())
            s->sendPayload(frame);
}

void RobotServer::onNewConnection() {
    while (QTcpSocket* socket = server_.nextPendingConnection()) {
        // Far beyond the limit not even a refusal is sent: a flood of connections must not
        // use up the daemon's file descriptors while each waits for its error frame.
        if (sessions_.size() >= 2 * options_.maxClients) {
            socket->abort();
            socket->deleteLater();
            continue;
        }
        const bool full = sessions_.size() >= options_.maxClients;
        auto* session = new ClientSession(socket, this);
        sessions_.append(session);
        connect(session, &ClientSession::closed, this,
                [this, session] { onSessionClosed(session); });
        log("connection from " + socket->peerAddress().toString() + ":" +
            QString::number(socket->peerPort()));
        if (full)
            session->refuse(protocol::errc::kTooManyClients,
                            "the robot serves at most " + std::to_string(options_.maxClients) +
                                " connections at once");
    }
}

void RobotServer::onSessionClosed(ClientSession* session) {
    sessions_.removeAll(session);
    if (controller_ == session) {
        controller_ = nullptr;
        // A robot must not keep moving for a controller that is gone.
        runtime_->controllerLost();
        log("controller disconnected: robot stopped if it was moving");
    }
    session->deleteLater();
}

void RobotServer::step() {
    // Run the robot clock at `speed` times the wall clock, in whole control periods.
    const qint64 now = clock_.elapsed();
    budget_ += (now - lastMs_) / 1000.0 * options_.speed;
    lastMs_ = now;
    const double dt = 0.05;
    int ticks = 0;
    QElapsedTimer wall;
    wall.start();
    while (budget_ >= dt && ticks < 400) {
        // Head images make some ticks slow: never hold the event loop (replies, telemetry)
        // for long; the robot clock then runs slower than --speed asks.
        if (wall.elapsed() > 40) {
            budget_ = std::min(budget_, dt);
            break;
        }
        runtime_->tick();
        budget_ -= dt;
        ++ticks;
        for (const auto& ev : runtime_->takeEvents()) {
            const auto* line = std::get_if<protocol::LogEvent>(&ev);
            if (line && line->level != protocol::LogLevel::Debug)
                log(QString::fromStdString(line->message));
            broadcast(protocol::serializeEvent(ev));
        }
        for (const auto& outcome : runtime_->takeMarkOutcomes()) {
            const QList<ClientSession*> sessions = sessions_; // as in broadcast()
            for (ClientSession* s : sessions)
                s->completeMark(outcome);
        }
    }
    if (ticks == 400)
        budget_ = 0; // the machine cannot keep up: drop the backlog
    // The simulator's ground-truth trace grows every tick; outside learning (whose map is
    // labelled from it at learn.stop) the last 10 minutes of robot time are plenty.
    if (SimulationFacet* sim = runtime_->backend().simulation();
        sim && runtime_->state() != protocol::RobotState::Learning &&
        runtime_->time() - truthTrimmedAt_ > 300.0) {
        sim->forgetTruthBefore(runtime_->time() - 600.0);
        truthTrimmedAt_ = runtime_->time();
    }
    keepState();
}

} // namespace waymark::robotd
