#include "load_connection.hpp"

#include <QDebug>

namespace waymark::load {

LoadConnection::LoadConnection(QString host, quint16 port, const QElapsedTimer& clock,
                               QObject* parent)
    : QObject(parent), host_(std::move(host)), port_(port), clock_(clock) {
    connect(&socket_, &QTcpSocket::connected, this, &LoadConnection::connected);
    connect(&socket_, &QTcpSocket::readyRead, this, &LoadConnection::onReadyRead);
    connect(&socket_, &QTcpSocket::disconnected, this, [this] {
        if (closingOnPurpose_)
            return;
        lost += pending_.size();
        pending_.clear();
        ++unexpectedCloses;
        emit closedByRobot();
    });
}

void LoadConnection::open() {
    closingOnPurpose_ = false;
    decoder_ = protocol::FrameDecoder();
    pending_.clear();
    socket_.connectToHost(host_, port_);
}

void LoadConnection::closeOnPurpose() {
    closingOnPurpose_ = true;
    pending_.clear();
    socket_.abort();
}

std::int64_t LoadConnection::request(const protocol::RequestBody& body,
                                     std::function<void(const protocol::Reply&)> onReply) {
    const std::int64_t id = nextId_++;
    const std::string frame = protocol::encodeFrame(protocol::serializeRequest(id, body));
    pending_[id] = {clock_.nsecsElapsed(), std::move(onReply)};
    ++sent;
    socket_.write(frame.data(), static_cast<qint64>(frame.size()));
    return id;
}

void LoadConnection::onReadyRead() {
    const QByteArray bytes = socket_.readAll();
    decoder_.feed(bytes.constData(), static_cast<std::size_t>(bytes.size()));
    while (const auto payload = decoder_.next()) {
        const auto message = protocol::parseServerMessage(*payload);
        if (const auto* reply = std::get_if<protocol::Reply>(&message)) {
            const auto it = reply->re ? pending_.find(*reply->re) : pending_.end();
            if (it == pending_.end())
                continue; // an error without id (the robot closes after it)
            latencies_ms.push_back((clock_.nsecsElapsed() - it->second.sentNs) / 1e6);
            ++answered;
            auto onReply = std::move(it->second.onReply);
            pending_.erase(it);
            if (onReply)
                onReply(*reply);
        } else if (const auto* e = std::get_if<protocol::Event>(&message)) {
            if (std::holds_alternative<protocol::TelemetryEvent>(*e))
                ++telemetry;
            emit event(*e);
        }
    }
}

} // namespace waymark::load
