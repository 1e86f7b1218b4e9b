#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <sys/types.h>

struct ssl_st;
struct ssl_ctx_st;

namespace waymark::cli {

// TLS over a connected blocking socket, client side (OpenSSL). The robot's certificate is not
// checked against any authority: a robot has a self-signed one and the caller pins its
// fingerprint (protocol/known_robots.hpp) before anything secret is sent.
class TlsChannel {
  public:
    // What read() returns when only TLS housekeeping (a session ticket) arrived: poll again.
    static constexpr ssize_t kNothingYet = -2;

    // Runs the handshake on `fd` (not owned; given 30 s send and receive timeouts, so neither
    // the handshake nor a half record can block for ever); throws std::runtime_error saying why
    // it failed.
    TlsChannel(int fd, const std::string& host, const std::string& address);
    ~TlsChannel();
    TlsChannel(const TlsChannel&) = delete;
    TlsChannel& operator=(const TlsChannel&) = delete;

    // The SHA-256 fingerprint of the robot's certificate (certificateFingerprint format).
    const std::string& peerFingerprint() const { return fingerprint_; }
    // Sends all of `data`; throws on failure.
    void write(const char* data, size_t size);
    // Reads what is available: > 0 bytes, 0 when the robot closed, kNothingYet. Throws on a TLS
    // error (a bad record, an alert) with OpenSSL's reason.
    ssize_t read(char* buffer, size_t size);
    // Whether decrypted bytes are buffered already (poll() on the socket would not see them).
    bool pending() const;

  private:
    struct Free {
        void operator()(ssl_ctx_st* p) const;
        void operator()(ssl_st* p) const;
    };
    std::unique_ptr<ssl_ctx_st, Free> ctx_;
    std::unique_ptr<ssl_st, Free> ssl_;
    std::string fingerprint_;
    bool broken_ = false; // a fatal error happened: no close_notify may be sent
};

} // namespace waymark::cli
