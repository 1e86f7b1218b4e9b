#pragma once

#include <QSslConfiguration>
#include <QTcpServer>

#include <optional>

class QSslCertificate;
class QSslKey;
class QSslSocket;
class QTcpSocket;

namespace waymark::robotd {

// A QTcpServer whose connections are QSslSockets carrying the robot's identity, still
// unencrypted: the session looks at the first bytes and starts the handshake only when they
// open a TLS record, so a plain client gets a readable `tls-required` error instead of a reset
// (QSslServer would start the handshake at once). Without an identity, plain QTcpSockets.
class TlsServer : public QTcpServer {
    Q_OBJECT
  public:
    // `config` empty: a plain server.
    explicit TlsServer(std::optional<QSslConfiguration> config, QObject* parent = nullptr);
    bool tls() const { return tls_; }

  protected:
    void incomingConnection(qintptr descriptor) override;

  private:
    bool tls_ = false;
    QSslConfiguration config_;
};

// Returns the configuration a robot serves with: its certificate and key, TLS 1.2 or later, no
// client certificates (clients are known by their token).
QSslConfiguration serverTlsConfiguration(const QSslCertificate& certificate, const QSslKey& key);

// Whether the first bytes a client sent open a TLS handshake record (content type 22, major
// version 3); a Waymark frame's length prefix never starts so (it would exceed the frame limit).
bool looksLikeTlsHello(const QByteArray& firstBytes);

// Bytes written to `socket` and not yet sent, counting what TLS has already encrypted.
qint64 unsentBytes(const QTcpSocket& socket);

} // namespace waymark::robotd
