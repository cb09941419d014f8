/// @file TlsPin.cxx
#include "TlsPin.h"

#include "wvc/core/Error.h"

#include <QCryptographicHash>
#include <QFile>
#include <QSslCertificate>
#include <QSslConfiguration>
#include <QSslSocket>

namespace wvc::client {

QString normalizedFingerprint(const std::string& text) {
    QString hex;
    for (char c : text) {
        if (c == ':' || c == ' ')
            continue;
        if (!std::isxdigit(static_cast<unsigned char>(c)))
            return QString();
        hex.append(QChar(c).toLower());
    }
    return hex.size() == 64 ? hex : QString();
}

QString certificateFingerprint(const QSslCertificate& certificate) {
    return QString::fromLatin1(
        QCryptographicHash::hash(certificate.toDer(), QCryptographicHash::Sha256).toHex());
}

void configureTls(QSslSocket& socket, const ViewerTlsSettings& tls) {
    QSslConfiguration config = socket.sslConfiguration();
    config.setProtocol(QSsl::TlsV1_2OrLater);
    config.setPeerVerifyMode(QSslSocket::VerifyPeer);
    if (!tls.caFile.empty()) {
        QFile file(QString::fromStdString(tls.caFile));
        if (!file.open(QIODevice::ReadOnly))
            throw InputError("cannot read the CA file " + tls.caFile);
        const auto cas = QSslCertificate::fromData(file.readAll(), QSsl::Pem);
        if (cas.isEmpty())
            throw InputError("no PEM certificate in " + tls.caFile);
        auto all = config.caCertificates();
        all.append(cas);
        config.setCaCertificates(all);
    }
    socket.setSslConfiguration(config);
}

} // namespace wvc::client
