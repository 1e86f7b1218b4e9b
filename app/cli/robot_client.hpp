#pragma once

#include "protocol/frame_codec.hpp"
#include "protocol/messages.hpp"

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace waymark::cli {

class TlsChannel;

// How RobotClient reaches a robot that serves TLS (docs/protocol.md §4.7).
struct TlsOptions {
    bool enabled = false;
    std::string fingerprint; // trust exactly this certificate (then the list is not used)
    std::string knownRobots; // the list of trusted robots; empty: defaultKnownRobotsPath()
    // Asked about a robot the list does not hold; true trusts it and adds it to the list.
    // Unset: such a robot is refused.
    std::function<bool(const std::string& address, const std::string& fingerprint)> trustNew;
};

// A refused request: the robot's error code and message.
struct RobotError : std::runtime_error {
    RobotError(std::string c, const std::string& message)
        : std::runtime_error(c + ": " + message), code(std::move(c)) {}
    std::string code;
};

// A blocking client of docs/protocol.md over a plain POSIX socket (the CLI and the benchmarks
// stay Qt-free), speaking through core/protocol's types: requests are serialised and every
// message read is parsed by the protocol's own code, as the studio's RobotLink does. Events
// that arrive while waiting for a reply are queued for waitEvent().
class RobotClient {
  public:
    // Connects to "HOST:PORT" (with `tls`, encrypted and pinned); throws std::runtime_error
    // with the reason: no connection, a failed handshake, an unknown or changed certificate.
    explicit RobotClient(const std::string& hostPort, const TlsOptions& tls = {});
    ~RobotClient();
    RobotClient(const RobotClient&) = delete;
    RobotClient& operator=(const RobotClient&) = delete;

    // Sends a request and returns its reply; throws RobotError when it says ok: false, and
    // std::runtime_error when the robot sends what the protocol cannot read.
    protocol::Reply request(const protocol::RequestBody& body);
    // Returns the first event (queued or new) for which `match` holds; throws on timeout.
    protocol::Event waitEvent(const std::function<bool(const protocol::Event&)>& match,
                              std::chrono::seconds timeout = std::chrono::seconds(600));
    // The SHA-256 fingerprint of the robot's TLS certificate; empty on a plain connection.
    std::string peerFingerprint() const;
    // Calls `observer` with the payload of every frame the robot sends, before it is parsed
    // (for tests and traces of the wire).
    void observePayloads(std::function<void(const std::string&)> observer) {
        observer_ = std::move(observer);
    }

  private:
    // The next reply or event; unknown event types (a newer robot) are skipped.
    std::variant<protocol::Reply, protocol::Event>
    readMessage(std::chrono::steady_clock::time_point deadline);

    // Connects (and with TLS checks the certificate); true when a new robot was just trusted.
    bool open(const std::string& hostPort, const TlsOptions& tls);
    void closeConnection();
    // Checks the robot's certificate against the pin or the list (may ask `tls.trustNew`);
    // true when the robot was not known and has just been trusted and added to the list.
    bool checkCertificate(const std::string& hostPort, const TlsOptions& tls);
    void sendAll(const std::string& bytes);

    int fd_ = -1;
    std::unique_ptr<TlsChannel> tls_;
    protocol::FrameDecoder decoder_;
    std::int64_t nextId_ = 1;
    std::vector<protocol::Event> events_;
    std::function<void(const std::string&)> observer_;
};

} // namespace waymark::cli
