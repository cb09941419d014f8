#include "ChannelListener.h"

#include "wvc/core/Error.h"

#include <QFile>
#include <QSslCertificate>
#include <QSslKey>
#include <QSslSocket>

namespace wvc {

namespace {

QByteArray readPem(const std::string& path, const char* what) {
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        throw InputError(std::string("cannot read the TLS ") + what + " " + path);
    return file.readAll();
}

QSslConfiguration loadTls(const std::string& certPath, const std::string& keyPath) {
    if (certPath.empty() || keyPath.empty())
        throw InputError("--tls-cert and --tls-key must be given together");
    if (!QSslSocket::supportsSsl())
        throw InputError("TLS requested but Qt has no TLS backend");
    const QList<QSslCertificate> chain =
        QSslCertificate::fromData(readPem(certPath, "certificate"));
    if (chain.isEmpty())
        throw InputError("no PEM certificate in " + certPath);
    const QByteArray keyPem = readPem(keyPath, "key");
    QSslKey key(keyPem, QSsl::Rsa, QSsl::Pem);
    if (key.isNull())
        key = QSslKey(keyPem, QSsl::Ec, QSsl::Pem);
    if (key.isNull())
        throw InputError("no usable RSA or EC PEM private key in " + keyPath);
    QSslConfiguration config = QSslConfiguration::defaultConfiguration();
    config.setLocalCertificateChain(chain);
    config.setPrivateKey(key);
    config.setPeerVerifyMode(QSslSocket::VerifyNone); // clients are not asked for certificates
    config.setProtocol(QSsl::TlsV1_2OrLater);
    return config;
}

} // namespace

ChannelListener::ChannelListener(const std::string& certPath, const std::string& keyPath) {
    if (!certPath.empty() || !keyPath.empty())
        tls_ = loadTls(certPath, keyPath);
}

void ChannelListener::incomingConnection(qintptr handle) {
    if (!tls_) {
        QTcpServer::incomingConnection(handle);
        return;
    }
    auto* socket = new QSslSocket(this);
    if (!socket->setSocketDescriptor(handle)) {
        delete socket;
        return;
    }
    socket->setSslConfiguration(*tls_);
    socket->startServerEncryption();
    addPendingConnection(socket);
}

} // namespace wvc
