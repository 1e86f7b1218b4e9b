#include "robot_link.hpp"

#include "base/input_error.hpp"
#include "base/tls_identity.hpp"
#include "protocol/known_robots.hpp"

#include <QCoreApplication>
#include <QSslSocket>

namespace waymark::studio {

using namespace waymark::protocol;

RobotLink::RobotLink(QObject* parent)
    : QObject(parent), socket_(new QSslSocket(this)),
      knownRobots_(QString::fromStdString(defaultKnownRobotsPath())) {
    qRegisterMetaType<TelemetryEvent>();
    qRegisterMetaType<MissionEvent>();
    qRegisterMetaType<LearnEvent>();
    connect(socket_, &QSslSocket::connected, this, [this] {
        if (!tls_)
            sayHello();
    });
    connect(socket_, &QSslSocket::encrypted, this, [this] {
        // Queued: Qt sends the handshake's last message after this signal returns, and the
        // check may ask a person (a nested event loop) — the robot must not wait for that.
        QMetaObject::invokeMethod(
            this,
            [this, generation = generation_] {
                if (generation == generation_ && state_ == State::Connecting &&
                    socket_->isEncrypted() && checkCertificate())
                    sayHello();
            },
            Qt::QueuedConnection);
    });
    connect(socket_, &QSslSocket::readyRead, this, &RobotLink::onReadyRead);
    connect(socket_, &QSslSocket::disconnected, this, [this] {
        const QString reason =
            dropReason_.isEmpty() ? tr("connection closed by the robot") : dropReason_;
        dropReason_.clear();
        pending_.clear();
        setState(State::Disconnected);
        emit disconnected(reason);
    });
    connect(socket_, &QSslSocket::errorOccurred, this, [this](QAbstractSocket::SocketError e) {
        // Only once TCP is up: a refused or unreachable robot is reported as such below.
        const bool handshake = tls_ && state_ == State::Connecting && !socket_->isEncrypted() &&
                               (e == QAbstractSocket::SslHandshakeFailedError ||
                                socket_->state() == QAbstractSocket::ConnectedState);
        if (handshake) {
            // Most often a plain robot, which reads the TLS hello as a bad frame.
            dropConnection(tr("TLS handshake failed (%1): is the robot serving TLS? A plain "
                              "robot is reached with the TLS box unticked")
                               .arg(socket_->errorString()));
            return;
        }
        if (state_ == State::Connecting && socket_->state() != QAbstractSocket::ConnectedState) {
            const QString reason = socket_->errorString();
            socket_->abort();
            pending_.clear();
            setState(State::Disconnected);
            emit disconnected(reason);
        }
    });
}

void RobotLink::sayHello() {
    Hello hello;
    hello.client = (clientName_ + ' ' + QCoreApplication::applicationVersion()).toStdString();
    hello.role = role_;
    if (!token_.isEmpty())
        hello.token = token_.toStdString();
    sendRaw(hello, [this](const Reply& reply) {
        if (!reply.ok) {
            // The code (busy, unauthorized, protocol-version) says why, whatever the text.
            emit requestFailed(QStringLiteral("hello"), QString::fromStdString(reply.error->code),
                               QString::fromStdString(reply.error->message));
            dropConnection(
                tr("robot refused hello: %1").arg(QString::fromStdString(reply.error->message)));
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

void RobotLink::connectToRobot(const QString& host, quint16 port, const QString& token, Role role,
                               bool tls) {
    if (state_ != State::Disconnected)
        disconnectFromRobot();
    token_ = token;
    role_ = role;
    tls_ = tls;
    ++generation_;
    host_ = host;
    port_ = port;
    address_ = host + ":" + QString::number(port);
    fingerprint_.clear();
    decoder_ = FrameDecoder();
    nextId_ = 1;
    setState(State::Connecting);
    if (!tls)
        return socket_->connectToHost(host, port);
    // A robot's certificate is self-signed: it is pinned below instead of verified.
    socket_->setPeerVerifyMode(QSslSocket::VerifyNone);
    socket_->connectToHostEncrypted(host, port);
}

bool RobotLink::checkCertificate() {
    const QByteArray der = socket_->peerCertificate().toDer();
    if (der.isEmpty()) {
        dropConnection(tr("the robot %1 sent no certificate").arg(address_));
        return false;
    }
    const std::string list = knownRobots_.toStdString();
    std::string expected;
    PinCheck check = PinCheck::Unknown;
    try {
        fingerprint_ = QString::fromStdString(certificateFingerprint(der.toStdString()));
        check = checkPin(readKnownRobots(list), address_.toStdString(), fingerprint_.toStdString(),
                         &expected);
    } catch (const std::exception& e) { // InputError, or a file system error on the way
        dropConnection(tr("cannot read the known robots: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    // Trusted earlier in this session though the list could not be written: not asked again.
    if (check == PinCheck::Unknown && trustedThisSession_.value(address_) == fingerprint_)
        check = PinCheck::Trusted;
    if (check == PinCheck::Trusted)
        return true;
    if (check == PinCheck::Changed) {
        dropConnection(
            tr("the certificate of %1 has CHANGED: %2 trusts SHA-256 %3, the robot "
               "now shows %4. Someone may be impersonating the robot; if it was "
               "given a new certificate, remove its line from that file.")
                .arg(address_, knownRobots_, QString::fromStdString(expected), fingerprint_));
        return false;
    }
    const QString address = address_;
    const QString fingerprint = fingerprint_;
    const int generation = generation_;
    if (!trustPrompt_ || !trustPrompt_(address, fingerprint)) {
        dropConnection(
            tr("the robot %1 was not trusted (certificate SHA-256 %2)").arg(address, fingerprint_));
        return false;
    }
    trustedThisSession_[address] = fingerprint;
    try {
        rememberRobot(list, address.toStdString(), fingerprint.toStdString());
    } catch (const std::exception& e) {
        emit logReceived(QStringLiteral("warn"),
                         tr("trusted for this session, but not remembered: %1")
                             .arg(QString::fromUtf8(e.what())));
    }
    // The prompt ran an event loop: code may have started another connection meanwhile (it
    // was not checked here: nothing is sent on it from this call) ...
    if (generation != generation_)
        return false;
    // ... or a person reading a fingerprint took longer than the robot's hello timeout: then
    // connect again, to a robot trusted now.
    if (state_ != State::Connecting || !socket_->isEncrypted()) {
        if (state_ == State::Disconnected)
            connectToRobot(host_, port_, token_, role_, true);
        return false;
    }
    return true;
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
