#include "robot_client.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace waymark::cli {

RobotClient::RobotClient(const std::string& hostPort) {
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
}

RobotClient::~RobotClient() {
    if (fd_ >= 0)
        ::close(fd_);
}

nlohmann::ordered_json RobotClient::readMessage(std::chrono::steady_clock::time_point deadline) {
    while (true) {
        if (auto payload = decoder_.next())
            return nlohmann::ordered_json::parse(*payload);
        if (decoder_.error())
            throw std::runtime_error("robot sent a bad frame: " + decoder_.error()->message);
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0)
            throw std::runtime_error("timed out waiting for the robot");
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, static_cast<int>(left.count())) <= 0)
            continue;
        char buf[65536];
        const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
        if (n <= 0)
            throw std::runtime_error("the robot closed the connection");
        decoder_.feed(buf, static_cast<std::size_t>(n));
    }
}

nlohmann::ordered_json RobotClient::request(const std::string& type,
                                            nlohmann::ordered_json fields) {
    const std::int64_t id = nextId_++;
    nlohmann::ordered_json msg{{"type", type}, {"id", id}};
    for (auto& [k, v] : fields.items())
        msg[k] = v;
    const std::string frame = protocol::encodeFrame(msg.dump());
    for (size_t sent = 0; sent < frame.size();) {
        const ssize_t n = ::send(fd_, frame.data() + sent, frame.size() - sent, MSG_NOSIGNAL);
        if (n <= 0)
            throw std::runtime_error(std::string("send failed: ") + std::strerror(errno));
        sent += static_cast<size_t>(n);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (true) {
        nlohmann::ordered_json m = readMessage(deadline);
        const std::string t = m.value("type", "");
        if (t == "reply" && m.contains("re") && m["re"] == id) {
            if (!m.value("ok", false))
                throw RobotError(m["error"].value("code", "?"), m["error"].value("message", ""));
            return m;
        }
        if (t.rfind("event.", 0) == 0)
            events_.push_back(std::move(m));
    }
}

nlohmann::ordered_json
RobotClient::waitEvent(const std::function<bool(const nlohmann::ordered_json&)>& match,
                       std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
        for (size_t i = 0; i < events_.size(); ++i)
            if (match(events_[i])) {
                nlohmann::ordered_json e = std::move(events_[i]);
                events_.erase(events_.begin() + static_cast<long>(i));
                return e;
            }
        events_.clear();
        nlohmann::ordered_json m = readMessage(deadline);
        if (m.value("type", "").rfind("event.", 0) == 0)
            events_.push_back(std::move(m));
    }
}

} // namespace waymark::cli
