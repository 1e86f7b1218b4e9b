#pragma once

#include "protocol/frame_codec.hpp"
#include "protocol/messages.hpp"

#include <chrono>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace waymark::cli {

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
    // Connects to "HOST:PORT"; throws std::runtime_error with the reason.
    explicit RobotClient(const std::string& hostPort);
    ~RobotClient();
    RobotClient(const RobotClient&) = delete;
    RobotClient& operator=(const RobotClient&) = delete;

    // Sends a request and returns its reply; throws RobotError when it says ok: false, and
    // std::runtime_error when the robot sends what the protocol cannot read.
    protocol::Reply request(const protocol::RequestBody& body);
    // Returns the first event (queued or new) for which `match` holds; throws on timeout.
    protocol::Event waitEvent(const std::function<bool(const protocol::Event&)>& match,
                              std::chrono::seconds timeout = std::chrono::seconds(600));
    // Calls `observer` with the payload of every frame the robot sends, before it is parsed
    // (for tests and traces of the wire).
    void observePayloads(std::function<void(const std::string&)> observer) {
        observer_ = std::move(observer);
    }

  private:
    // The next reply or event; unknown event types (a newer robot) are skipped.
    std::variant<protocol::Reply, protocol::Event>
    readMessage(std::chrono::steady_clock::time_point deadline);

    int fd_ = -1;
    protocol::FrameDecoder decoder_;
    std::int64_t nextId_ = 1;
    std::vector<protocol::Event> events_;
    std::function<void(const std::string&)> observer_;
};

} // namespace waymark::cli
