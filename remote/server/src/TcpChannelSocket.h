#pragma once
/// @file TcpChannelSocket.h
/// @brief Private: a ChannelSocket over an accepted QTcpSocket (or QSslSocket): the two TCP
/// channels of the wvc protocol.

#include "ChannelSocket.h"

#include "wvc/server/ServerConfig.h"

#include <QMetaObject>

#include <vector>

class QHostAddress;
class QTcpSocket;

namespace wvc {

/// @brief An accepted TCP or TLS socket with the server's socket options applied.
class TcpChannelSocket : public ChannelSocket {
public:
    /// Takes `socket` (it becomes the Connection's child); sets the read buffer, the send
    /// buffer and dead-peer detection from `limits`.
    TcpChannelSocket(QTcpSocket* socket, const ServerLimits& limits);
    ~TcpChannelSocket() override;

    QObject* object() override;
    void watch(Events events) override;
    std::string peerAddress() const override;
    std::uint16_t peerPort() const override;
    std::int64_t write(const std::uint8_t* data, std::size_t size) override;
    std::int64_t bytesToWrite() const override;
    std::int64_t bytesAvailable() const override;
    std::int64_t read(char* into, std::int64_t max) override;
    void discardInput() override;
    void closeGracefully() override;
    void abort() override;

private:
    void shutdownWrite();
    QTcpSocket* socket_;
    Events events_;
    std::vector<QMetaObject::Connection> links_;
    bool writeShutDown_ = false;
};

/// An IP address as text, IPv4-mapped IPv6 addresses as IPv4.
std::string addressText(const QHostAddress& address);
/// The peer's IP address of `socket` as text (addressText).
std::string peerAddressOf(const QTcpSocket& socket);
/// Sets keep-alive probing and TCP_USER_TIMEOUT on an accepted socket so that the kernel
/// notices a peer that is gone without a word within about `deadPeerMs` (0: no change).
void setDeadPeerDetection(qintptr descriptor, int deadPeerMs);
/// Dead-peer detection and the send buffer of `limits` on an accepted socket.
void applySocketLimits(QTcpSocket& socket, const ServerLimits& limits);

} // namespace wvc
