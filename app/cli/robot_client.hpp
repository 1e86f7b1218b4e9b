#pragma once

#include "protocol/frame_codec.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace waymark::cli {

// A refused request: the robot's error code and message.
struct RobotError : std::runtime_error {
    RobotError(std::string c, const std::string& message)
        : std::runtime_error(c + ": " + message), code(std::move(c)) {}
    std::string code;
};

// A blocking client of docs/protocol.md over a plain POSIX socket (the CLI and the benchmarks
// stay Qt-free). Events that arrive while waiting for a reply are queued for waitEvent().
class RobotClient {
  public:
    // Connects to "HOST:PORT"; throws std::runtime_error with the reason.
    explicit RobotClient(const std::string& hostPort);
    ~RobotClient();
    RobotClient(const RobotClient&) = delete;
    RobotClient& operator=(const RobotClient&) = delete;

    // Sends a request and returns the reply object; throws RobotError when it says ok: false.
    nlohmann::ordered_json
    request(const std::string& type,
            nlohmann::ordered_json fields = nlohmann::ordered_json::object());
    // Returns the first event (queued or new) for which `match` holds; throws on timeout.
    nlohmann::ordered_json
    waitEvent(const std::function<bool(const nlohmann::ordered_json&)>& match,
              std::chrono::seconds timeout = std::chrono::seconds(600));

  private:
    nlohmann::ordered_json readMessage(std::chrono::steady_clock::time_point deadline);

    int fd_ = -1;
    protocol::FrameDecoder decoder_;
    std::int64_t nextId_ = 1;
    std::vector<nlohmann::ordered_json> events_;
};

} // namespace waymark::cli
