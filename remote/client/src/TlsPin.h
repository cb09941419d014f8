#pragma once
/// @file TlsPin.h
/// @brief TLS set-up of a client socket: extra CAs and SHA-256 certificate pinning (private).

#include "wvc/client/ViewerSettings.h"

#include <QString>

class QSslSocket;
class QSslCertificate;

namespace wvc::client {

/// Normalizes a fingerprint: lower-case hex without colons or spaces; empty if not 64 hex.
QString normalizedFingerprint(const std::string& text);
/// SHA-256 of the certificate's DER bytes, lower-case hex.
QString certificateFingerprint(const QSslCertificate& certificate);
/// Applies the CA file (throws InputError when unreadable) and TLS 1.2+ to the socket.
void configureTls(QSslSocket& socket, const ViewerTlsSettings& tls);

} // namespace wvc::client
