#include "tls_server.hpp"

#include <QSslCertificate>
#include <QSslKey>
#include <QSslSocket>

#include <unistd.h>

#include <utility>

namespace waymark::robotd {

TlsServer::TlsServer(std::optional<QSslConfiguration> config, QObject* parent)
    : QTcpServer(parent), tls_(config.has_value()) {
    if (config)
        config_ = std::move(*config);
}

QSslConfiguration serverTlsConfiguration(const QSslCertificate& certificate, const QSslKey& key) {
    QSslConfiguration config = QSslConfiguration::defaultConfiguration();
    config.setLocalCertificate(certificate);
    config.setPrivateKey(key);
    // Clients are known by their token, not by certificates.
    config.setPeerVerifyMode(QSslSocket::VerifyNone);
    config.setProtocol(QSsl::TlsV1_2OrLater);
    return config;
}

void TlsServer::incomingConnection(qintptr descriptor) {
    if (!tls_)
        return QTcpServer::incomingConnection(descriptor);
    auto* socket = new QSslSocket(this);
    if (!socket->setSocketDescriptor(descriptor)) {
        delete socket;
        ::close(static_cast<int>(descriptor)); // the socket did not take it over
        return;
    }
    socket->setSslConfiguration(config_);
    addPendingConnection(socket);
}

bool looksLikeTlsHello(const QByteArray& firstBytes) {
    return firstBytes.size() >= 2 && static_cast<unsigned char>(firstBytes[0]) == 0x16 &&
           static_cast<unsigned char>(firstBytes[1]) == 0x03;
}

qint64 unsentBytes(const QTcpSocket& socket) {
    const auto* ssl = qobject_cast<const QSslSocket*>(&socket);
    return socket.bytesToWrite() + (ssl ? ssl->encryptedBytesToWrite() : 0);
}

} // namespace waymark::robotd
