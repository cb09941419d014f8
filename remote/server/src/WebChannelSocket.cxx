#include "WebChannelSocket.h"

#include "TcpChannelSocket.h"

#include <QWebSocket>

#include <algorithm>
#include <cstring>

namespace wvc {

WebChannelSocket::WebChannelSocket(QWebSocket* socket, std::uint64_t maxIncomingBytes)
    : socket_(socket) {
    socket_->setMaxAllowedIncomingMessageSize(maxIncomingBytes);
    socket_->setMaxAllowedIncomingFrameSize(maxIncomingBytes);
    // One protocol message, one WebSocket frame: no fragments to reassemble on the phone.
    socket_->setOutgoingFrameSize(QWebSocket::maxOutgoingFrameSize());
    socket_->setReadBufferSize(1 << 20);
}

WebChannelSocket::~WebChannelSocket() {
    for (const QMetaObject::Connection& link : links_)
        QObject::disconnect(link);
}

QObject* WebChannelSocket::object() {
    return socket_;
}

void WebChannelSocket::watch(Events events) {
    events_ = std::move(events);
    links_.push_back(QObject::connect(socket_, &QWebSocket::binaryMessageReceived, socket_,
                                      [this](const QByteArray& m) { take(m); }));
    // Text is no part of the protocol: its bytes go to the parser, which refuses them.
    links_.push_back(QObject::connect(socket_, &QWebSocket::textMessageReceived, socket_,
                                      [this](const QString& m) { take(m.toUtf8()); }));
    links_.push_back(QObject::connect(socket_, &QWebSocket::bytesWritten, socket_,
                                      [this](qint64) { events_.progressed(); }));
    links_.push_back(
        QObject::connect(socket_, &QWebSocket::disconnected, socket_, [this] { events_.gone(); }));
}

void WebChannelSocket::take(const QByteArray& message) {
    if (readAt_ > 0 && readAt_ == inbox_.size()) {
        inbox_.clear();
        readAt_ = 0;
    }
    inbox_.append(message);
    events_.readable();
}

std::string WebChannelSocket::peerAddress() const {
    return addressText(socket_->peerAddress());
}

std::uint16_t WebChannelSocket::peerPort() const {
    return socket_->peerPort();
}

std::int64_t WebChannelSocket::wireBytes(std::size_t payload) {
    const std::int64_t header = payload < 126 ? 2 : payload <= 0xffff ? 4 : 10;
    return header + static_cast<std::int64_t>(payload);
}

std::int64_t WebChannelSocket::write(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes =
        QByteArray::fromRawData(reinterpret_cast<const char*>(data), static_cast<int>(size));
    return socket_->sendBinaryMessage(bytes) > 0 ? wireBytes(size) : 0;
}

std::int64_t WebChannelSocket::bytesToWrite() const {
    return socket_->bytesToWrite();
}

std::int64_t WebChannelSocket::bytesAvailable() const {
    return inbox_.size() - readAt_;
}

std::int64_t WebChannelSocket::read(char* into, std::int64_t max) {
    const std::int64_t n = std::min(max, bytesAvailable());
    std::memcpy(into, inbox_.constData() + readAt_, static_cast<std::size_t>(n));
    readAt_ += n;
    if (readAt_ == inbox_.size()) {
        inbox_.clear();
        readAt_ = 0;
    }
    return n;
}

void WebChannelSocket::discardInput() {
    inbox_.clear();
    readAt_ = 0;
}

void WebChannelSocket::closeGracefully() {
    // The close frame queues behind the Refusal; the peer answers it and the socket closes.
    socket_->close(QWebSocketProtocol::CloseCodeNormal);
}

void WebChannelSocket::abort() {
    socket_->abort();
}

} // namespace wvc
