#include "client_session.hpp"

#include "base/sha256.hpp"
#include "protocol/error_codes.hpp"
#include "robot_server.hpp"
#include "tls_server.hpp"

#include <QSslSocket>

#include <cmath>

namespace waymark::robotd {

namespace errc = protocol::errc;

ClientSession::ClientSession(QTcpSocket* socket, RobotServer* server)
    : QObject(server), socket_(socket), server_(server) {
    socket->setParent(this);
    connect(socket, &QTcpSocket::readyRead, this, &ClientSession::onReadyRead);
    connect(socket, &QTcpSocket::disconnected, this, &ClientSession::closed);
    connect(&telemetry_, &QTimer::timeout, this, &ClientSession::sendTelemetry);
    // A coarse timer may fire up to 5 % late, which would show as a lower telemetry rate.
    telemetry_.setTimerType(Qt::PreciseTimer);
    // A connection that never says hello would hold a slot for ever (docs/protocol.md §4.6).
    const double timeout = server->options().helloTimeout;
    helloTimer_.setSingleShot(true);
    connect(&helloTimer_, &QTimer::timeout, this, [this, timeout] {
        if (!role_ && !closing_)
            closeAfterError(errc::kHelloTimeout,
                            "no hello within " + QString::number(timeout).toStdString() + " s");
    });
    helloTimer_.start(static_cast<int>(std::lround(timeout * 1000.0)));
    if (auto* ssl = qobject_cast<QSslSocket*>(socket)) {
        awaitingTls_ = true;
        connect(ssl, &QSslSocket::encrypted, this,
                [this] { server_->log("TLS established with " + peerName()); });
        connect(ssl, &QSslSocket::errorOccurred, this, [this, ssl](QAbstractSocket::SocketError e) {
            if (e == QAbstractSocket::RemoteHostClosedError || closing_)
                return;
            server_->log("closing a TLS connection from " + peerName() + ": " + ssl->errorString());
            closing_ = true;
            telemetry_.stop();
            ssl->abort();
        });
    }
}

QString ClientSession::peerName() const {
    return socket_ ? socket_->peerAddress().toString() + ":" + QString::number(socket_->peerPort())
                   : QStringLiteral("a closed connection");
}

ClientSession::~ClientSession() = default;

void ClientSession::sendPayload(const std::string& payload, bool droppable) {
    if (!socket_ || closing_ || socket_->state() != QAbstractSocket::ConnectedState)
        return;
    const qint64 limit = server_->options().maxQueueBytes;
    const bool controller = role_ == protocol::Role::Controller;
    // The controller is never dropped: it loses telemetry frames while its reader lags.
    if (controller && droppable && unsentBytes(*socket_) > limit)
        return;
    const std::string frame = protocol::encodeFrame(payload);
    socket_->write(frame.data(), static_cast<qint64>(frame.size()));
    if (!controller && unsentBytes(*socket_) > limit) {
        // No error frame: the queue that would carry it is what is full.
        server_->log(
            "dropping a client that reads too slowly: " + QString::number(unsentBytes(*socket_)) +
            " bytes unsent, limit " + QString::number(limit));
        closing_ = true;
        telemetry_.stop();
        socket_->abort(); // emits disconnected(): the server forgets the session
    }
}

void ClientSession::refuse(std::string_view code, const std::string& message) {
    // A TLS client could not read a plain error: it is sent once the handshake is done (a
    // plain client to a TLS port gets tls-required instead).
    if (auto* ssl = qobject_cast<QSslSocket*>(socket_.data()); ssl && !ssl->isEncrypted()) {
        connect(ssl, &QSslSocket::encrypted, this, [this, c = std::string(code), message] {
            if (!closing_)
                closeAfterError(c, message);
        });
        // A refused client gets 2 s for its handshake, not the whole hello timeout: idle
        // connections beyond the limit must not pile up.
        QTimer::singleShot(2000, this, [this] {
            if (closing_ || !socket_)
                return;
            closing_ = true;
            telemetry_.stop();
            socket_->abort();
        });
        return;
    }
    closeAfterError(code, message);
}

void ClientSession::reply(std::int64_t id, const nlohmann::ordered_json& fields) {
    sendReply(protocol::makeReply(id, fields));
}

void ClientSession::fail(std::optional<std::int64_t> id, std::string_view code,
                         const std::string& message) {
    sendReply(protocol::makeError(id, code, message));
}

void ClientSession::sendReply(const std::string& payload) {
    if (outbox_.empty())
        return sendPayload(payload);
    outbox_.push_back({0, 0, payload});
}

void ClientSession::flushReplies() {
    while (!outbox_.empty() && outbox_.front().ticket == 0) {
        sendPayload(outbox_.front().payload);
        outbox_.pop_front();
    }
}

void ClientSession::completeMark(const MarkOutcome& outcome) {
    for (auto& r : outbox_)
        if (r.ticket == outcome.ticket) {
            r.payload = outcome.error
                            ? protocol::makeError(r.id, outcome.error->code, outcome.error->message)
                            : protocol::makeReply(r.id, protocol::toFields(outcome.reply));
            r.ticket = 0;
        }
    flushReplies();
}

void ClientSession::closeAfterError(std::string_view code, const std::string& message,
                                    std::optional<std::int64_t> id) {
    if (auto* ssl = qobject_cast<QSslSocket*>(socket_.data());
        ssl && ssl->mode() != QSslSocket::UnencryptedMode && !ssl->isEncrypted()) {
        // Mid-handshake nothing readable can be sent, and a graceful close would wait for a
        // handshake that may never end.
        server_->log("closing a connection during its TLS handshake: " +
                     QString::fromStdString(std::string(code) + ": " + message));
        closing_ = true;
        telemetry_.stop();
        ssl->abort();
        return;
    }
    fail(id, code, message);
    server_->log("closing a connection: " +
                 QString::fromStdString(std::string(code) + ": " + message));
    closing_ = true;
    telemetry_.stop();
    if (socket_)
        socket_->disconnectFromHost(); // flushes the error reply first
}

void ClientSession::startTlsIfAsked() {
    auto* ssl = qobject_cast<QSslSocket*>(socket_.data());
    // peek() leaves the bytes for the handshake to read.
    const QByteArray first = ssl->peek(2);
    if (first.size() < 2)
        return; // wait for a second byte
    awaitingTls_ = false;
    if (!looksLikeTlsHello(first))
        return closeAfterError(errc::kTlsRequired,
                               "this robot accepts TLS connections only: connect with TLS "
                               "(waymark-cli --tls, the studio's TLS box)");
    // What follows arrives decrypted, in later readyRead signals.
    ssl->startServerEncryption();
}

void ClientSession::onReadyRead() {
    if (!socket_ || closing_)
        return;
    if (awaitingTls_)
        return startTlsIfAsked();
    const QByteArray bytes = socket_->readAll();
    decoder_.feed(bytes.constData(), static_cast<std::size_t>(bytes.size()));
    while (!closing_) {
        const auto payload = decoder_.next();
        if (!payload)
            break;
        const protocol::RequestParse parsed = protocol::parseRequest(*payload);
        if (const auto* err = std::get_if<protocol::ProtocolError>(&parsed)) {
            if (err->code == errc::kBadJson) {
                closeAfterError(err->code, err->message);
                return;
            }
            fail(err->id, err->code, err->message);
            continue;
        }
        handle(std::get<protocol::Request>(parsed));
    }
    if (const auto& e = decoder_.error(); e && !closing_)
        closeAfterError(e->code, e->message);
}

namespace {

protocol::Pose wirePose(const Pose2& p) {
    return {p.x(), p.y(), p.theta};
}

// The mission part of telemetry and status: null when no mission runs.
std::optional<protocol::MissionProgress> wireMission(const Telemetry& t) {
    if (t.mission_id.empty())
        return std::nullopt;
    return protocol::MissionProgress{t.mission_id, std::int64_t(t.step), t.progress};
}

} // namespace

void ClientSession::sendTelemetry() {
    const Telemetry t = server_->runtime().telemetry();
    protocol::TelemetryEvent e;
    e.t = t.t;
    e.state = t.state;
    e.pose = wirePose(t.pose);
    e.velocity = {t.v, t.w};
    e.mission = wireMission(t);
    e.corrections = t.corrections;
    if (t.truth_pose)
        e.truth_pose = wirePose(*t.truth_pose);
    e.pose_error_m = t.pose_error_m;
    e.topo = t.topo;
    sendPayload(protocol::serializeEvent(e), /*droppable=*/true);
}

void ClientSession::handle(const protocol::Request& request) {
    using namespace protocol;
    const auto id = request.id;
    RobotRuntime& rt = server_->runtime();
    auto done = [&](const CommandResult& r,
                    nlohmann::ordered_json fields = nlohmann::ordered_json::object()) {
        server_->keepState(); // a learned map or an accepted mission is on disk before "ok"
        if (r)
            fail(id, r->code, r->message);
        else
            reply(id, fields);
    };

    if (const auto* hello = std::get_if<Hello>(&request.body)) {
        if (role_)
            return fail(id, errc::kBadState, "hello was already said on this connection");
        if (hello->protocol != kProtocolVersion)
            return fail(id, errc::kProtocolVersion,
                        "this robot speaks protocol " + std::to_string(kProtocolVersion) +
                            ", not " + std::to_string(hello->protocol));
        const std::string& token = server_->options().token.toStdString();
        if (!token.empty() && !secretsEqual(hello->token.value_or(""), token))
            return fail(id, errc::kUnauthorized,
                        hello->token ? "wrong token" : "this robot requires a token");
        if (hello->role == Role::Observer && !server_->observerSlotFree()) {
            closeAfterError(errc::kTooManyClients,
                            "all " + std::to_string(server_->options().maxClients - 1) +
                                " observer slots are taken (the last is kept for a controller)",
                            id);
            return;
        }
        if (hello->role == Role::Controller && !server_->claimController(this))
            return fail(id, errc::kBusy, "another controller is connected; connect as an observer");
        role_ = hello->role;
        helloTimer_.stop();
        server_->log(QString::fromStdString("hello from \"" + hello->client + "\" as " +
                                            std::string(toString(hello->role))));
        return reply(id, toFields(HelloReply{kProtocolVersion, "waymarkd", hello->role,
                                             rt.backend().simulated()}));
    }
    if (!role_)
        return fail(id, errc::kNotHello, "say hello first");
    if (isCommand(request.body) && role_ != Role::Controller)
        return fail(id, errc::kForbidden, "observers may not send commands");

    std::visit(
        [&](const auto& body) {
            using T = std::decay_t<decltype(body)>;
            if constexpr (std::is_same_v<T, StatusRequest>) {
                const Telemetry t = rt.telemetry();
                StatusReply status{t.state, wirePose(t.pose), std::nullopt, wireMission(t)};
                if (!rt.mapId().empty())
                    status.map_id = rt.mapId();
                reply(id, toFields(status));
            } else if constexpr (std::is_same_v<T, MapGet>) {
                const std::optional<MapGetReply> map = rt.mapReply();
                if (!map)
                    return fail(id, errc::kNoMap, "the robot has no map: learn one first");
                reply(id, toFields(*map));
            } else if constexpr (std::is_same_v<T, LearnStart>) {
                done(rt.startLearning(body.modality, body.mode.value_or("")));
            } else if constexpr (std::is_same_v<T, LearnMark>) {
                std::uint64_t ticket = 0;
                if (const auto r = rt.mark(body, ticket))
                    return fail(id, r->code, r->message);
                if (ticket == 0)
                    return reply(id);
                // The reply waits for the sweep's end (RobotServer::step delivers it).
                outbox_.push_back({ticket, id, {}});
            } else if constexpr (std::is_same_v<T, Teleop>) {
                done(rt.teleop(body.v, body.w));
            } else if constexpr (std::is_same_v<T, LearnTour>) {
                done(rt.startTour(body.via));
            } else if constexpr (std::is_same_v<T, LearnStop>) {
                std::string mapId;
                const auto r = rt.stopLearning(mapId);
                done(r, toFields(LearnStopReply{mapId}));
            } else if constexpr (std::is_same_v<T, MissionUpload>) {
                std::string missionId;
                const auto r = rt.uploadMission(body.mission_json, body.sha256, missionId);
                done(r, toFields(MissionUploadReply{missionId}));
            } else if constexpr (std::is_same_v<T, MissionGet>) {
                std::string text;
                const auto r = rt.missionText(body.mission_id, text);
                done(r, toFields(MissionGetReply{body.mission_id, text, sha256Hex(text)}));
            } else if constexpr (std::is_same_v<T, MissionStart>) {
                done(rt.startMission(body.mission_id));
            } else if constexpr (std::is_same_v<T, MissionPause>) {
                done(rt.pause());
            } else if constexpr (std::is_same_v<T, MissionResume>) {
                done(rt.resume());
            } else if constexpr (std::is_same_v<T, MissionAbort>) {
                done(rt.abort());
            } else if constexpr (std::is_same_v<T, Estop>) {
                rt.estop();
                server_->log("EMERGENCY STOP");
                reply(id);
            } else if constexpr (std::is_same_v<T, TelemetrySubscribe>) {
                if (body.rate_hz <= 0)
                    telemetry_.stop();
                else
                    telemetry_.start(
                        std::max(1, static_cast<int>(std::lround(1000.0 / body.rate_hz))));
                reply(id);
            } else if constexpr (std::is_same_v<T, PoseSet>) {
                done(rt.setPose(Pose2(body.x, body.y, body.theta)));
            } else if constexpr (std::is_same_v<T, SimPlace>) {
                SimulationFacet* sim = rt.backend().simulation();
                if (!sim)
                    return fail(id, errc::kNotSimulated, "sim.place needs a simulated robot");
                if (const auto r = rt.checkCarry())
                    return fail(id, r->code, r->message);
                sim->place(Pose2(body.x, body.y, body.theta));
                rt.robotCarried();
                reply(id);
            } else {
                fail(id, errc::kUnknownType, "unhandled request");
            }
        },
        request.body);
}

} // namespace waymark::robotd
