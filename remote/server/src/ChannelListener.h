#pragma once
/// @file ChannelListener.h
/// @brief Private: the one listening socket for both channels; wraps each accepted
/// connection in TLS (QSslSocket, server mode) when a certificate is configured.

#include <QSslConfiguration>
#include <QTcpServer>

#include <optional>
#include <string>

namespace wvc {

/// @brief QTcpServer that hands out QSslSocket connections when TLS is on.
class ChannelListener : public QTcpServer {
public:
    /// Plain TCP when both paths are empty; throws InputError when the files are unusable.
    ChannelListener(const std::string& certPath, const std::string& keyPath);
    bool tls() const { return tls_.has_value(); }

protected:
    void incomingConnection(qintptr handle) override;

private:
    std::optional<QSslConfiguration> tls_;
};

} // namespace wvc
