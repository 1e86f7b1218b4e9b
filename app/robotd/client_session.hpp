#pragma once

#include "protocol/frame_codec.hpp"
#include "protocol/messages.hpp"
#include "robot/robot_runtime.hpp"

#include <QObject>
#include <QPointer>
#include <QTcpSocket>
#include <QTimer>

#include <deque>

namespace waymark::robotd {

class RobotServer;

// One client connection: frames in, one reply per request, events and telemetry out. A framing
// error or invalid JSON gets an error reply, then the connection closes; the daemon keeps
// serving everyone else. Replies leave in request order: a learn.mark whose head sweep is still
// running holds back the replies of later requests (which are still carried out at once, so
// that an estop acts immediately) until its own reply is ready.
class ClientSession : public QObject {
    Q_OBJECT
  public:
    ClientSession(QTcpSocket* socket, RobotServer* server);
    ~ClientSession() override;

    bool greeted() const { return role_.has_value(); }
    // Whether this session said hello as an observer.
    bool observer() const { return role_ == protocol::Role::Observer; }
    // Sends one frame holding `payload` (JSON text). Past the daemon's queue limit an observer
    // is dropped; the controller keeps everything but `droppable` frames (telemetry), which
    // are skipped until its queue drains.
    void sendPayload(const std::string& payload, bool droppable = false);
    // Refuses the connection with error `code` and closes it (e.g. too many clients); on a TLS
    // connection once its handshake is done, so the client can read why.
    void refuse(std::string_view code, const std::string& message);
    // Delivers the end of a head sweep if this session asked for it (its `ticket`).
    void completeMark(const MarkOutcome& outcome);

  signals:
    void closed();

  private:
    void onReadyRead();
    // On a TLS server, looks at the first bytes: a TLS hello starts the handshake, anything
    // else gets `tls-required` and the connection closes.
    void startTlsIfAsked();
    QString peerName() const;
    void handle(const protocol::Request& request);
    void reply(std::int64_t id,
               const nlohmann::ordered_json& fields = nlohmann::ordered_json::object());
    void fail(std::optional<std::int64_t> id, std::string_view code, const std::string& message);
    // Sends error `code` (as the reply to request `id`, if any), then closes the connection.
    void closeAfterError(std::string_view code, const std::string& message,
                         std::optional<std::int64_t> id = std::nullopt);
    void sendTelemetry();
    // Sends a reply now, or queues it behind a reply still pending.
    void sendReply(const std::string& payload);
    void flushReplies();

    QPointer<QTcpSocket> socket_;
    RobotServer* server_;
    protocol::FrameDecoder decoder_;
    std::optional<protocol::Role> role_;
    QTimer telemetry_;
    QTimer helloTimer_; // closes the connection when no hello came in time
    bool closing_ = false;
    bool awaitingTls_ = false; // a TLS server's connection whose first bytes are not read yet
    struct PendingReply {
        std::uint64_t ticket = 0; // 0: `payload` is ready
        std::int64_t id = 0;
        std::string payload;
    };
    std::deque<PendingReply> outbox_;
};

} // namespace waymark::robotd
