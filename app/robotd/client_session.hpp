#pragma once

#include "protocol/frame_codec.hpp"
#include "protocol/messages.hpp"

#include <QObject>
#include <QPointer>
#include <QTcpSocket>
#include <QTimer>

namespace waymark::robotd {

class RobotServer;

// One client connection: frames in, one reply per request, events and telemetry out. A framing
// error or invalid JSON gets an error reply, then the connection closes; the daemon keeps
// serving everyone else.
class ClientSession : public QObject {
    Q_OBJECT
  public:
    ClientSession(QTcpSocket* socket, RobotServer* server);
    ~ClientSession() override;

    bool greeted() const { return role_.has_value(); }
    // Sends one frame holding `payload` (JSON text).
    void sendPayload(const std::string& payload);

  signals:
    void closed();

  private:
    void onReadyRead();
    void handle(const protocol::Request& request);
    void reply(std::int64_t id,
               const nlohmann::ordered_json& fields = nlohmann::ordered_json::object());
    void fail(std::optional<std::int64_t> id, std::string_view code, const std::string& message);
    void closeAfterError(std::string_view code, const std::string& message);
    void sendTelemetry();

    QPointer<QTcpSocket> socket_;
    RobotServer* server_;
    protocol::FrameDecoder decoder_;
    std::optional<protocol::Role> role_;
    QTimer telemetry_;
    bool closing_ = false;
};

} // namespace waymark::robotd
