#include "robot_client.hpp"

#include "base/input_error.hpp"
#include "protocol/known_robots.hpp"
#include "tls_channel.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace waymark::cli {

RobotClient::RobotClient(const std::string& hostPort, const TlsOptions& tls) {
    // After a person trusted a new robot the connection may have outlived the robot's hello
    // timeout: connect again, to a robot that is known now.
    if (open(hostPort, tls)) {
        const std::string trusted = tls_->peerFingerprint();
        closeConnection();
        // The person already said yes to this certificate: the list is not asked again (it
        // may not have been writable), and another certificate is refused.
        TlsOptions pinned = tls;
        pinned.fingerprint = trusted;
        open(hostPort, pinned);
    }
}

void RobotClient::closeConnection() {
    tls_.reset();
    if (fd_ >= 0)
        ::close(fd_);
    fd_ = -1;
}

bool RobotClient::open(const std::string& hostPort, const TlsOptions& tls) {
    const auto colon = hostPort.rfind(':');
    if (colon == std::string::npos || colon == 0)
        throw std::runtime_error("expected HOST:PORT, got \"" + hostPort + "\"");
    const std::string host = hostPort.substr(0, colon), port = hostPort.substr(colon + 1);
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* res = nullptr;
    if (const int rc = getaddrinfo(host.c_str(), port.c_str(), &hints, &res); rc != 0)
        throw std::runtime_error(hostPort + ": " + gai_strerror(rc));
    std::string lastError = "no address";
    for (addrinfo* a = res; a; a = a->ai_next) {
        fd_ = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
        if (fd_ < 0)
            continue;
        if (::connect(fd_, a->ai_addr, a->ai_addrlen) == 0)
            break;
        lastError = std::strerror(errno);
        ::close(fd_);
        fd_ = -1;
    }
    freeaddrinfo(res);
    if (fd_ < 0)
        throw std::runtime_error("cannot connect to " + hostPort + ": " + lastError);
    if (!tls.enabled)
        return false;
    try {
        tls_ = std::make_unique<TlsChannel>(fd_, host, hostPort);
        return checkCertificate(hostPort, tls);
    } catch (...) {
        closeConnection();
        throw;
    }
}

bool RobotClient::checkCertificate(const std::string& hostPort, const TlsOptions& tls) {
    const std::string got = tls_->peerFingerprint();
    if (!tls.fingerprint.empty()) {
        if (protocol::normalizeFingerprint(tls.fingerprint) != got)
            throw std::runtime_error(
                "the certificate of " + hostPort + " has SHA-256 " + got + ", not the " +
                protocol::normalizeFingerprint(tls.fingerprint) + " given: not connecting");
        return false;
    }
    const std::string list =
        tls.knownRobots.empty() ? protocol::defaultKnownRobotsPath() : tls.knownRobots;
    std::string expected;
    switch (protocol::checkPin(protocol::readKnownRobots(list), hostPort, got, &expected)) {
    case protocol::PinCheck::Trusted:
        return false;
    case protocol::PinCheck::Changed:
        throw std::runtime_error(
            "the certificate of " + hostPort + " has CHANGED: " + list + " trusts SHA-256 " +
            expected + ", the robot now shows " + got +
            ". Someone may be impersonating the robot; if it was given a new certificate, "
            "remove its line from " +
            list + " and connect again");
    case protocol::PinCheck::Unknown:
        if (!tls.trustNew || !tls.trustNew(hostPort, got))
            throw std::runtime_error(
                "the robot " + hostPort + " is not in " + list + "; its certificate has SHA-256 " +
                got +
                ". Compare it with the robot's (waymarkd logs it at start), then connect "
                "with --accept-new to trust it, or --fingerprint to pin it for this run");
        protocol::rememberRobot(list, hostPort, got);
        return true;
    }
    return false;
}

std::string RobotClient::peerFingerprint() const {
    return tls_ ? tls_->peerFingerprint() : std::string();
}

void RobotClient::sendAll(const std::string& bytes) {
    if (tls_)
        return tls_->write(bytes.data(), bytes.size());
    for (size_t sent = 0; sent < bytes.size();) {
        const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
        if (n <= 0)
            throw std::runtime_error(std::string("send failed: ") + std::strerror(errno));
        sent += static_cast<size_t>(n);
    }
}

RobotClient::~RobotClient() {
    closeConnection();
}

std::variant<protocol::Reply, protocol::Event>
RobotClient::readMessage(std::chrono::steady_clock::time_point deadline) {
    while (true) {
        if (auto payload = decoder_.next()) {
            if (observer_)
                observer_(*payload);
            auto parsed = protocol::parseServerMessage(*payload);
            if (auto* reply = std::get_if<protocol::Reply>(&parsed))
                return std::move(*reply);
            if (auto* event = std::get_if<protocol::Event>(&parsed))
                return std::move(*event);
            const auto& e = std::get<protocol::ProtocolError>(parsed);
            if (e.code == "unknown-type")
                continue; // an event this client does not know (docs/protocol.md)
            throw std::runtime_error("the robot sent a message the protocol cannot read (" +
                                     e.code + "): " + e.message);
        }
        if (decoder_.error())
            throw std::runtime_error("robot sent a bad frame: " + decoder_.error()->message);
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0)
            throw std::runtime_error("timed out waiting for the robot");
        if (!tls_ || !tls_->pending()) {
            pollfd p{fd_, POLLIN, 0};
            if (::poll(&p, 1, static_cast<int>(left.count())) <= 0)
                continue;
        }
        char buf[65536];
        const ssize_t n = tls_ ? tls_->read(buf, sizeof buf) : ::recv(fd_, buf, sizeof buf, 0);
        if (n == TlsChannel::kNothingYet)
            continue;
        if (n <= 0)
            throw std::runtime_error("the robot closed the connection");
        decoder_.feed(buf, static_cast<std::size_t>(n));
    }
}

protocol::Reply RobotClient::request(const protocol::RequestBody& body) {
    const std::int64_t id = nextId_++;
    sendAll(protocol::encodeFrame(protocol::serializeRequest(id, body)));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (true) {
        auto m = readMessage(deadline);
        if (auto* event = std::get_if<protocol::Event>(&m)) {
            events_.push_back(std::move(*event));
            continue;
        }
        auto& reply = std::get<protocol::Reply>(m);
        // An error without `re` is about the connection (tls-required, too-many-clients,
        // bad-json): the robot closes it, so no reply to this request will come.
        if (!reply.re && !reply.ok && reply.error)
            throw RobotError(reply.error->code, reply.error->message);
        if (reply.re != id)
            continue; // a late reply to an earlier request that timed out
        if (!reply.ok)
            throw RobotError(reply.error->code, reply.error->message);
        return std::move(reply);
    }
}

protocol::Event RobotClient::waitEvent(const std::function<bool(const protocol::Event&)>& match,
                                       std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
        for (size_t i = 0; i < events_.size(); ++i)
            if (match(events_[i])) {
                protocol::Event e = std::move(events_[i]);
                events_.erase(events_.begin() + static_cast<long>(i));
                return e;
            }
        events_.clear();
        if (auto m = readMessage(deadline); auto* event = std::get_if<protocol::Event>(&m))
            events_.push_back(std::move(*event));
    }
}

} // namespace waymark::cli
