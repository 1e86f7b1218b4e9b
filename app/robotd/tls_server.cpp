#include "tls_server.hpp"

#include <QSslCertificate>
#include <QSslKey>
#include <QSslSocket>

#include <unistd.h>

namespace waymark::robotd {

TlsServer::TlsServer(const std::optional<TlsIdentity>& identity, QObject* parent)
    : QTcpServer(parent), tls_(identity.has_value()) {
    if (!identity)
        return;
    config_ = QSslConfiguration::defaultConfiguration();
    config_.setLocalCertificate(
        QSslCertificate(QByteArray::fromStdString(identity->certificate_pem), QSsl::Pem));
    const QSsl::KeyAlgorithm algorithm = identity->key_algorithm == "ec" ? QSsl::Ec : QSsl::Rsa;
    config_.setPrivateKey(
        QSslKey(QByteArray::fromStdString(identity->key_pem), algorithm, QSsl::Pem));
    // Clients are known by their token, not by certificates.
    config_.setPeerVerifyMode(QSslSocket::VerifyNone);
    config_.setProtocol(QSsl::TlsV1_2OrLater);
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
