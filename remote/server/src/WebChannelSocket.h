#pragma once
/// @file WebChannelSocket.h
/// @brief Private: a ChannelSocket over a QWebSocket (the browser viewer): each binary message
/// holds whole protocol messages, server to client one per WebSocket message; what comes in
/// is parsed as one byte stream, so the parser's limits hold as on TCP.

#include "ChannelSocket.h"

#include <QByteArray>
#include <QMetaObject>

#include <vector>

class QWebSocket;

namespace wvc {

/// @brief One accepted WebSocket: one channel (rendering or command) of a browser viewer.
class WebChannelSocket : public ChannelSocket {
public:
    /// Takes `socket`; WebSocket messages and frames larger than `maxIncomingBytes` close it
    /// (close code 1009) before they are buffered.
    WebChannelSocket(QWebSocket* socket, std::uint64_t maxIncomingBytes);
    ~WebChannelSocket() override;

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

    /// Bytes on the wire of one unmasked (server to client) frame holding `payload` bytes.
    static std::int64_t wireBytes(std::size_t payload);

private:
    void take(const QByteArray& message);
    QWebSocket* socket_;
    Events events_;
    std::vector<QMetaObject::Connection> links_;
    QByteArray inbox_;        ///< received, not read yet
    std::int64_t readAt_ = 0; ///< of inbox_, already read
};

} // namespace wvc
