#include "robot_link.hpp"

#include <QCoreApplication>
#include <QTcpSocket>

namespace waymark::studio {

using namespace waymark::protocol;

RobotLink::RobotLink(QObject* parent) : QObject(parent), socket_(new QTcpSocket(this)) {
    qRegisterMetaType<TelemetryEvent>();
    qRegisterMetaType<MissionEvent>();
    qRegisterMetaType<LearnEvent>();
    connect(socket_, &QTcpSocket::connected, this, [this] {
        Hello hello;
        hello.client = "waymark-studio " + QCoreApplication::applicationVersion().toStdString();
        hello.role = role_;
        if (!token_.isEmpty())
            hello.token = token_.toStdString();
        sendRaw(hello, [this](const Reply& reply) {
            if (!reply.ok) {
                // The code (busy, unauthorized, protocol-version) says why, whatever the text.
                emit requestFailed(QStringLiteral("hello"),
                                   QString::fromStdString(reply.error->code),
                                   QString::fromStdString(reply.error->message));
                dropConnection(tr("robot refused hello: %1")
                                   .arg(QString::fromStdString(reply.error->message)));
                return;
            }
            try {
                const HelloReply r = parseHelloReply(reply.fields);
                server_ = QString::fromStdString(r.server);
                simulation_ = r.simulation;
            } catch (const std::exception& e) {
                dropConnection(tr("bad hello reply: %1").arg(QString::fromUtf8(e.what())));
                return;
            }
            setState(State::Connected);
            emit connected(server_, simulation_);
        });
    });
    connect(socket_, &QTcpSocket::readyRead, this, &RobotLink::onReadyRead);
    connect(socket_, &QTcpSocket::disconnected, this, [this] {
        const QString reason =
            dropReason_.isEmpty() ? tr("connection closed by the robot") : dropReason_;
        dropReason_.clear();
        pending_.clear();
        setState(State::Disconnected);
        emit disconnected(reason);
    });
    connect(socket_, &QTcpSocket::errorOccurred, this, [this](QAbstractSocket::SocketError) {
        if (state_ == State::Connecting && socket_->state() != QAbstractSocket::ConnectedState) {
            const QString reason = socket_->errorString();
            socket_->abort();
            pending_.clear();
            setState(State::Disconnected);
            emit disconnected(reason);
        }
    });
}

RobotLink::~RobotLink() {
    socket_->disconnect(this);
    socket_->abort();
}

void RobotLink::setState(State s) {
    if (s == state_)
        return;
    state_ = s;
    emit stateChanged(s);
}

void RobotLink::connectToRobot(const QString& host, quint16 port, const QString& token, Role role) {
    if (state_ != State::Disconnected)
        disconnectFromRobot();
    token_ = token;
    role_ = role;
    decoder_ = FrameDecoder();
    nextId_ = 1;
    setState(State::Connecting);
    socket_->connectToHost(host, port);
}

void RobotLink::disconnectFromRobot() {
    if (state_ == State::Disconnected)
        return;
    dropReason_ = tr("disconnected");
    if (socket_->state() == QAbstractSocket::ConnectedState) {
        socket_->disconnectFromHost();
    } else {
        socket_->abort();
        pending_.clear();
        dropReason_.clear();
        setState(State::Disconnected);
        emit disconnected(tr("disconnected"));
    }
}

void RobotLink::dropConnection(const QString& reason) {
    dropReason_ = reason;
    socket_->abort(); // emits disconnected when it was connected
    if (state_ != State::Disconnected) {
        pending_.clear();
        dropReason_.clear();
        setState(State::Disconnected);
        emit disconnected(reason);
    }
}

qint64 RobotLink::send(const RequestBody& body, ReplyHandler onReply) {
    if (state_ != State::Connected)
        return -1;
    return sendRaw(body, std::move(onReply));
}

qint64 RobotLink::sendRaw(const RequestBody& body, ReplyHandler onReply) {
    const std::int64_t id = nextId_++;
    const std::string frame = encodeFrame(serializeRequest(id, body));
    pending_[id] = Pending{std::string(requestType(body)), std::move(onReply)};
    socket_->write(frame.data(), static_cast<qint64>(frame.size()));
    return id;
}

void RobotLink::onReadyRead() {
    const QByteArray bytes = socket_->readAll();
    decoder_.feed(bytes.constData(), static_cast<size_t>(bytes.size()));
    while (auto payload = decoder_.next()) {
        handle(*payload);
        if (state_ == State::Disconnected)
            return;
    }
    if (decoder_.error())
        dropConnection(tr("unreadable data from the robot: %1")
                           .arg(QString::fromStdString(decoder_.error()->message)));
}

void RobotLink::handle(const std::string& payload) {
    const ServerMessageParse parsed = parseServerMessage(payload);
    if (const auto* reply = std::get_if<Reply>(&parsed)) {
        if (!reply->re) {
            // The robot could not read what we sent and closes the connection.
            dropConnection(tr("robot error: %1")
                               .arg(QString::fromStdString(reply->error ? reply->error->message
                                                                        : std::string("unknown"))));
            return;
        }
        auto it = pending_.find(*reply->re);
        if (it == pending_.end())
            return;
        Pending p = std::move(it->second);
        pending_.erase(it);
        if (!reply->ok && reply->error)
            emit requestFailed(QString::fromStdString(p.type),
                               QString::fromStdString(reply->error->code),
                               QString::fromStdString(reply->error->message));
        if (p.handler)
            p.handler(*reply);
    } else if (const auto* event = std::get_if<Event>(&parsed)) {
        std::visit(
            [this](const auto& e) {
                using T = std::decay_t<decltype(e)>;
                if constexpr (std::is_same_v<T, TelemetryEvent>)
                    emit telemetryReceived(e);
                else if constexpr (std::is_same_v<T, MissionEvent>)
                    emit missionEventReceived(e);
                else if constexpr (std::is_same_v<T, LearnEvent>)
                    emit learnEventReceived(e);
                else if constexpr (std::is_same_v<T, LogEvent>)
                    emit logReceived(QString::fromUtf8(toString(e.level).data(),
                                                       static_cast<int>(toString(e.level).size())),
                                     QString::fromStdString(e.message));
            },
            *event);
    }
    // Unknown event types and unreadable messages are skipped (protocol.md: versioning).
}

} // namespace waymark::studio
