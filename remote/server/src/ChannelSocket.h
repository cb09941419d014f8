#pragma once
/// @file ChannelSocket.h
/// @brief Private: the byte stream under one Connection: an accepted TCP (or TLS) socket, or
/// a WebSocket whose binary messages carry the same protocol bytes. The Connection (parser,
/// limits, timeouts, caps) is the same for both; only this part differs.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

class QObject;

namespace wvc {

/// @brief What a Connection needs of its transport, whatever it is.
class ChannelSocket {
public:
    /// @brief Called on the network thread when something happens on the socket.
    struct Events {
        std::function<void()> readable;   ///< bytes wait to be read
        std::function<void()> progressed; ///< some queued bytes were taken by the kernel
        std::function<void()> gone;       ///< the peer closed (or the socket failed)
    };

    virtual ~ChannelSocket() = default;
    /// The Qt object to parent to the Connection (it is deleted with it).
    virtual QObject* object() = 0;
    /// Starts reporting; the handlers are dropped again when this object is destroyed.
    virtual void watch(Events events) = 0;
    /// The peer's IP address (IPv4-mapped IPv6 addresses as IPv4) and port.
    virtual std::string peerAddress() const = 0;
    virtual std::uint16_t peerPort() const = 0;
    /// Queues `size` bytes of whole protocol messages; returns the bytes it queued on the
    /// wire (a WebSocket adds its frame header).
    virtual std::int64_t write(const std::uint8_t* data, std::size_t size) = 0;
    /// Wire bytes queued and not yet taken by the kernel.
    virtual std::int64_t bytesToWrite() const = 0;
    virtual std::int64_t bytesAvailable() const = 0;
    virtual std::int64_t read(char* into, std::int64_t max) = 0;
    /// Reads and drops whatever came in.
    virtual void discardInput() = 0;
    /// Sends what is queued, then ends the stream the transport's own way (FIN, a TLS close
    /// notify, a WebSocket close frame); the peer's data is still drained meanwhile.
    virtual void closeGracefully() = 0;
    /// Closes at once.
    virtual void abort() = 0;
};

} // namespace wvc
