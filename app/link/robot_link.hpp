#pragma once

#include "protocol/frame_codec.hpp"
#include "protocol/messages.hpp"

#include <QHash>
#include <QMetaType>
#include <QObject>
#include <QString>

#include <functional>
#include <map>

class QSslSocket;

Q_DECLARE_METATYPE(waymark::protocol::TelemetryEvent)
Q_DECLARE_METATYPE(waymark::protocol::MissionEvent)
Q_DECLARE_METATYPE(waymark::protocol::LearnEvent)

namespace waymark::studio {

// The studio's (and the VDA 5050 bridge's) client of the robot protocol (docs/protocol.md): one TCP
// connection, hello as controller (or observer), numbered requests whose replies are matched by id,
// events turned into signals.
class RobotLink : public QObject {
    Q_OBJECT
  public:
    enum class State { Disconnected, Connecting, Connected };
    Q_ENUM(State)
    using ReplyHandler = std::function<void(const protocol::Reply&)>;

    explicit RobotLink(QObject* parent = nullptr);
    ~RobotLink() override;

    // Asked about a TLS robot the known-robots list does not hold: true trusts it (and adds it
    // to the list). Unset: such a robot is refused.
    using TrustPrompt = std::function<bool(const QString& address, const QString& fingerprint)>;

    // Connects and says hello; connected() follows once the robot accepted it. With `tls` the
    // connection is encrypted and the robot's certificate must match the known-robots list
    // (or be trusted through the prompt) before hello, and so the token, is sent.
    void connectToRobot(const QString& host, quint16 port, const QString& token = {},
                        protocol::Role role = protocol::Role::Controller, bool tls = false);
    void setTrustPrompt(TrustPrompt prompt) { trustPrompt_ = std::move(prompt); }
    // The name hello gives the robot, for its logs (default "waymark-studio").
    void setClientName(const QString& name) { clientName_ = name; }
    // The list of trusted robots (default protocol::defaultKnownRobotsPath()).
    void setKnownRobotsFile(const QString& path) { knownRobots_ = path; }
    QString knownRobotsFile() const { return knownRobots_; }
    // The fingerprint of the TLS robot connected (empty on a plain connection).
    QString peerFingerprint() const { return fingerprint_; }
    void disconnectFromRobot();
    State state() const { return state_; }
    bool isSimulation() const { return simulation_; }
    QString serverName() const { return server_; }

    // Sends a request (only once connected); `onReply` gets its reply, ok or not. A failed reply
    // is also reported through requestFailed. Returns the request id, or -1 when not connected.
    qint64 send(const protocol::RequestBody& body, ReplyHandler onReply = {});

  signals:
    void stateChanged(waymark::studio::RobotLink::State state);
    void connected(const QString& server, bool simulation);
    void disconnected(const QString& reason);
    void requestFailed(const QString& type, const QString& code, const QString& message);
    void telemetryReceived(const waymark::protocol::TelemetryEvent& event);
    void missionEventReceived(const waymark::protocol::MissionEvent& event);
    void learnEventReceived(const waymark::protocol::LearnEvent& event);
    void logReceived(const QString& level, const QString& message);

  private:
    void setState(State s);
    void sayHello();
    // After the TLS handshake: the certificate against the list; false when refused.
    bool checkCertificate();
    void onReadyRead();
    void handle(const std::string& payload);
    void dropConnection(const QString& reason);
    qint64 sendRaw(const protocol::RequestBody& body, ReplyHandler onReply);

    QSslSocket* socket_;
    protocol::FrameDecoder decoder_;
    State state_ = State::Disconnected;
    std::int64_t nextId_ = 1;
    struct Pending {
        std::string type;
        ReplyHandler handler;
    };
    std::map<std::int64_t, Pending> pending_;
    QString token_;
    protocol::Role role_ = protocol::Role::Controller;
    QString server_;
    bool simulation_ = false;
    QString dropReason_;
    bool tls_ = false;
    QString host_;
    quint16 port_ = 0;
    QString address_; // "HOST:PORT" as given, the key in the known-robots list
    QString fingerprint_;
    QString knownRobots_;
    TrustPrompt trustPrompt_;
    QString clientName_ = QStringLiteral("waymark-studio");
    int generation_ = 0;                         // counts connectToRobot calls
    QHash<QString, QString> trustedThisSession_; // address -> fingerprint a person accepted
};

} // namespace waymark::studio
