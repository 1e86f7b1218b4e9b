#include "tls_channel.hpp"

#include "base/tls_identity.hpp"

#include <openssl/err.h>
#include <openssl/ssl.h>
#include <openssl/x509.h>
#include <sys/socket.h>
#include <sys/time.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

namespace waymark::cli {

namespace {

// The reason for the last failure: OpenSSL's newest queued error, else errno's text, else
// `fallback`. Clears the queue.
std::string failureReason(const std::string& fallback) {
    const unsigned long e = ERR_peek_last_error();
    ERR_clear_error();
    if (e != 0) {
        const char* reason = ERR_reason_error_string(e);
        if (reason)
            return reason;
    }
    if (errno != 0)
        return std::strerror(errno);
    return fallback;
}

// Bounds blocking reads and writes on `fd`: a robot that stops mid-handshake or mid-record
// gives an error after 30 s instead of a hang.
void setTimeouts(int fd) {
    timeval t{30, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &t, sizeof t);
    setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &t, sizeof t);
}

} // namespace

void TlsChannel::Free::operator()(ssl_ctx_st* p) const {
    SSL_CTX_free(p);
}
void TlsChannel::Free::operator()(ssl_st* p) const {
    SSL_free(p);
}

TlsChannel::TlsChannel(int fd, const std::string& host, const std::string& address) {
    // SSL_write has no MSG_NOSIGNAL: a robot that hangs up must give an error, not kill us.
    std::signal(SIGPIPE, SIG_IGN);
    ERR_clear_error();
    ctx_.reset(SSL_CTX_new(TLS_client_method()));
    if (!ctx_)
        throw std::runtime_error("TLS: " + failureReason("cannot create a context"));
    SSL_CTX_set_min_proto_version(ctx_.get(), TLS1_2_VERSION);
    SSL_CTX_set_verify(ctx_.get(), SSL_VERIFY_NONE, nullptr); // pinned by fingerprint instead
    ssl_.reset(SSL_new(ctx_.get()));
    if (!ssl_ || SSL_set_fd(ssl_.get(), fd) != 1)
        throw std::runtime_error("TLS: " + failureReason("cannot set up the connection"));
    // Without auto-retry a read that only met a session ticket returns, so the caller's
    // deadline keeps counting.
    SSL_clear_mode(ssl_.get(), SSL_MODE_AUTO_RETRY);
    SSL_set_tlsext_host_name(ssl_.get(), host.c_str());
    setTimeouts(fd);
    errno = 0;
    if (SSL_connect(ssl_.get()) != 1) {
        broken_ = true;
        throw std::runtime_error("TLS handshake with " + address + " failed (" +
                                 failureReason("the robot closed the connection") +
                                 "): is the robot serving TLS? A plain robot is reached "
                                 "without --tls");
    }
    X509* cert = SSL_get1_peer_certificate(ssl_.get());
    unsigned char* der = nullptr;
    const int n = cert ? i2d_X509(cert, &der) : 0;
    const std::string bytes = n > 0 ? std::string(reinterpret_cast<char*>(der), size_t(n)) : "";
    OPENSSL_free(der);
    X509_free(cert);
    if (bytes.empty())
        throw std::runtime_error("TLS: " + address + " sent no certificate");
    fingerprint_ = certificateFingerprint(bytes);
}

TlsChannel::~TlsChannel() {
    if (ssl_ && !broken_)
        SSL_shutdown(ssl_.get()); // close_notify; not allowed after a fatal error
}

void TlsChannel::write(const char* data, size_t size) {
    ERR_clear_error();
    errno = 0;
    size_t written = 0;
    if (size > 0 && SSL_write_ex(ssl_.get(), data, size, &written) != 1) {
        broken_ = true;
        throw std::runtime_error("send failed: " + failureReason("TLS write error"));
    }
}

ssize_t TlsChannel::read(char* buffer, size_t size) {
    ERR_clear_error();
    errno = 0;
    size_t got = 0;
    if (SSL_read_ex(ssl_.get(), buffer, size, &got) == 1)
        return static_cast<ssize_t>(got);
    switch (SSL_get_error(ssl_.get(), 0)) {
    case SSL_ERROR_ZERO_RETURN:
        return 0; // close_notify
    case SSL_ERROR_WANT_READ:
    case SSL_ERROR_WANT_WRITE:
        if (errno == EAGAIN || errno == EWOULDBLOCK) {
            broken_ = true;
            throw std::runtime_error("the robot stopped sending in the middle of a TLS record");
        }
        return kNothingYet;
    case SSL_ERROR_SYSCALL:
        broken_ = true;
        if (errno == 0)
            return 0; // the robot closed without close_notify
        throw std::runtime_error("TLS read failed: " + failureReason("connection error"));
    default:
        broken_ = true;
        throw std::runtime_error("TLS error from the robot: " + failureReason("bad record"));
    }
}

bool TlsChannel::pending() const {
    return SSL_pending(ssl_.get()) > 0;
}

} // namespace waymark::cli
