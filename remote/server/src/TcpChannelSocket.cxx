#include "TcpChannelSocket.h"

#include <QHostAddress>
#include <QSslSocket>
#include <QTcpSocket>

#include <algorithm>

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

namespace wvc {

std::string addressText(const QHostAddress& address) {
    bool mapped = false;
    const quint32 v4 = address.toIPv4Address(&mapped);
    return (mapped ? QHostAddress(v4) : address).toString().toStdString();
}

std::string peerAddressOf(const QTcpSocket& socket) {
    return addressText(socket.peerAddress());
}

void setDeadPeerDetection(qintptr descriptor, int deadPeerMs) {
    if (descriptor < 0 || deadPeerMs <= 0)
        return;
    const int fd = static_cast<int>(descriptor);
    const int on = 1;
    const int idleS = std::max(1, deadPeerMs / 2000);     // first probe after half the time
    const int intervalS = std::max(1, deadPeerMs / 6000); // then three probes
    const int probes = 3;
    const unsigned userTimeout = static_cast<unsigned>(deadPeerMs);
    ::setsockopt(fd, SOL_SOCKET, SO_KEEPALIVE, &on, sizeof on);
    ::setsockopt(fd, IPPROTO_TCP, TCP_KEEPIDLE, &idleS, sizeof idleS);
    ::setsockopt(fd, IPPROTO_TCP, TCP_KEEPINTVL, &intervalS, sizeof intervalS);
    ::setsockopt(fd, IPPROTO_TCP, TCP_KEEPCNT, &probes, sizeof probes);
    ::setsockopt(fd, IPPROTO_TCP, TCP_USER_TIMEOUT, &userTimeout, sizeof userTimeout);
}

void applySocketLimits(QTcpSocket& socket, const ServerLimits& limits) {
    setDeadPeerDetection(socket.socketDescriptor(), limits.tcpDeadPeerMs);
    if (limits.socketSendBufferBytes > 0)
        socket.setSocketOption(QAbstractSocket::SendBufferSizeSocketOption,
                               limits.socketSendBufferBytes);
}

TcpChannelSocket::TcpChannelSocket(QTcpSocket* socket, const ServerLimits& limits)
    : socket_(socket) {
    socket_->setReadBufferSize(1 << 20);
    applySocketLimits(*socket_, limits);
}

TcpChannelSocket::~TcpChannelSocket() {
    for (const QMetaObject::Connection& link : links_)
        QObject::disconnect(link);
}

QObject* TcpChannelSocket::object() {
    return socket_;
}

void TcpChannelSocket::watch(Events events) {
    events_ = std::move(events);
    links_.push_back(
        QObject::connect(socket_, &QTcpSocket::readyRead, socket_, [this] { events_.readable(); }));
    links_.push_back(QObject::connect(socket_, &QTcpSocket::bytesWritten, socket_,
                                      [this](qint64) { events_.progressed(); }));
    links_.push_back(
        QObject::connect(socket_, &QTcpSocket::disconnected, socket_, [this] { events_.gone(); }));
}

std::string TcpChannelSocket::peerAddress() const {
    return peerAddressOf(*socket_);
}

std::uint16_t TcpChannelSocket::peerPort() const {
    return socket_->peerPort();
}

std::int64_t TcpChannelSocket::write(const std::uint8_t* data, std::size_t size) {
    return socket_->write(reinterpret_cast<const char*>(data), static_cast<qint64>(size));
}

std::int64_t TcpChannelSocket::bytesToWrite() const {
    return socket_->bytesToWrite();
}

std::int64_t TcpChannelSocket::bytesAvailable() const {
    return socket_->bytesAvailable();
}

std::int64_t TcpChannelSocket::read(char* into, std::int64_t max) {
    return socket_->read(into, max);
}

void TcpChannelSocket::discardInput() {
    socket_->readAll();
}

void TcpChannelSocket::closeGracefully() {
    // Lingering close: send what is queued (a Refusal), then FIN, and drain what the peer
    // still sends for a moment, so that its unread data never turns our close into a reset
    // that would discard the Refusal before the peer reads it.
    // TLS keeps its own buffers below bytesToWrite(): close it the ordinary way.
    if (qobject_cast<QSslSocket*>(socket_))
        socket_->disconnectFromHost();
    else if (socket_->bytesToWrite() == 0)
        shutdownWrite();
    else
        links_.push_back(QObject::connect(socket_, &QTcpSocket::bytesWritten, socket_, [this] {
            if (socket_->bytesToWrite() == 0)
                shutdownWrite();
        }));
}

void TcpChannelSocket::shutdownWrite() {
    if (writeShutDown_)
        return;
    writeShutDown_ = true;
    const qintptr fd = socket_->socketDescriptor();
    if (fd >= 0)
        ::shutdown(static_cast<int>(fd), SHUT_WR);
}

void TcpChannelSocket::abort() {
    socket_->abort();
}

} // namespace wvc
