#pragma once

#include "protocol/frame_codec.hpp"
#include "protocol/messages.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QTcpSocket>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace waymark::load {

// One client connection of the load run: frames out and in through core/protocol, every
// request's reply matched by id and timed. Requests still unanswered when the robot closes the
// connection count as lost; when the load run closes it itself, they are forgotten.
class LoadConnection : public QObject {
    Q_OBJECT
  public:
    LoadConnection(QString host, quint16 port, const QElapsedTimer& clock,
                   QObject* parent = nullptr);

    // Connects; connected() follows.
    void open();
    // Closes on purpose: unanswered requests are not lost.
    void closeOnPurpose();
    bool isOpen() const { return socket_.state() == QAbstractSocket::ConnectedState; }
    // Sends a request; `onReply` gets its reply. Returns the request id.
    std::int64_t request(const protocol::RequestBody& body,
                         std::function<void(const protocol::Reply&)> onReply = {});
    // Requests sent and not answered yet.
    std::size_t pending() const { return pending_.size(); }

    // Figures of this connection over its lifetime (all reconnects).
    std::vector<double> latencies_ms;
    std::size_t sent = 0, answered = 0, lost = 0, telemetry = 0;
    std::size_t unexpectedCloses = 0;

  signals:
    void connected();
    void event(const protocol::Event& e);
    // The robot closed the connection (not closeOnPurpose()).
    void closedByRobot();

  private:
    void onReadyRead();

    struct Pending {
        qint64 sentNs = 0;
        std::function<void(const protocol::Reply&)> onReply;
    };
    QString host_;
    quint16 port_;
    const QElapsedTimer& clock_;
    QTcpSocket socket_;
    protocol::FrameDecoder decoder_;
    std::map<std::int64_t, Pending> pending_;
    std::int64_t nextId_ = 1;
    bool closingOnPurpose_ = false;
};

} // namespace waymark::load
