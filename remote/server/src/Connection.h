#pragma once
/// @file Connection.h
/// @brief Private: one accepted connection on the network thread, over TCP, TLS or a
/// WebSocket (ChannelSocket): incremental parsing with the protocol's limits, handshake, idle
/// and stalled-send timeouts, a message rate limit, its place under the connection caps, and
/// closing with a logged reason.

#include "ChannelSocket.h"

#include "wvc/protocol/MessageParser.h"
#include "wvc/server/ConnectionAdmission.h"
#include "wvc/server/ServerConfig.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <deque>
#include <functional>
#include <memory>
#include <string>

namespace wvc {

class Connection;

/// @brief What a Connection reports to the server core (network thread).
class ConnectionEvents {
public:
    virtual ~ConnectionEvents() = default;
    virtual void onMessage(Connection& connection, protocol::Message&& message) = 0;
    virtual void onClosed(Connection& connection) = 0;
    virtual void onBytesWritten(Connection& connection) = 0;
};

/// @brief One channel of one client (or a connection still waiting for its hello).
class Connection : public QObject {
public:
    enum class Role { Pending, Rendering, Command };

    /// `ticket`: the connection's place under the caps, given back when it is destroyed.
    Connection(std::unique_ptr<ChannelSocket> socket, const ServerLimits& limits,
               ConnectionEvents& events, std::function<void(const std::string&)> log,
               ConnectionAdmission::Ticket ticket = {});

    void send(const protocol::Message& message);
    /// `frame`: the bytes are one Frame message (counted by unsentFrames()).
    void sendBytes(const std::vector<std::uint8_t>& bytes, bool frame = false);
    /// Sends a Refusal, logs the reason (unless `logIt` is false) and closes.
    void refuse(protocol::RefusalReason reason, const std::string& text, bool logIt = true);
    /// Ignores the peer from now on and refuses after `delayMs` (a throttled wrong token).
    void refuseAfter(int delayMs, protocol::RefusalReason reason, const std::string& text,
                     bool logIt);
    /// Logs the reason (unless `logIt` is false) and closes (pending output is flushed for a
    /// moment first).
    void close(const std::string& reason, bool logIt = true);

    bool isClosed() const { return closed_; }
    Role role() const { return role_; }
    std::uint32_t clientId() const { return clientId_; }
    /// The handshake is done: this connection now belongs to client `id`.
    void attach(Role role, std::uint32_t id);
    /// "ADDR:PORT" of the peer.
    const std::string& peer() const { return peer_; }
    /// The peer's IP address alone (IPv4-mapped IPv6 addresses as IPv4).
    const std::string& peerAddress() const { return peerAddress_; }
    /// Bytes written to the socket and not yet sent.
    std::int64_t unsentBytes() const;
    /// Frames written to the socket that the kernel has not taken in full yet.
    int unsentFrames() const { return closed_ ? 0 : static_cast<int>(frameEnds_.size()); }

private:
    void readAvailable();
    void onBytesWritten();
    bool withinRate();
    std::unique_ptr<ChannelSocket> socket_;
    ServerLimits limits_;
    ConnectionEvents& events_;
    std::function<void(const std::string&)> log_;
    protocol::MessageParser parser_{protocol::Sender::Client};
    QTimer handshakeTimer_;
    QTimer idleTimer_;
    QTimer stallTimer_; ///< runs while unsent bytes wait and the peer takes none
    QElapsedTimer rateWindow_;
    int messagesInWindow_ = 0;
    Role role_ = Role::Pending;
    std::uint32_t clientId_ = 0;
    bool closed_ = false;
    bool refusing_ = false; ///< a refusal is scheduled; the peer is not listened to
    std::string peer_;
    std::string peerAddress_;
    ConnectionAdmission::Ticket ticket_;
    std::int64_t bytesReceived_ = 0;     ///< all bytes read from the peer
    std::int64_t bytesQueued_ = 0;       ///< all bytes handed to the socket
    std::int64_t bytesTaken_ = 0;        ///< of them, taken by the kernel (wire bytes)
    std::deque<std::int64_t> frameEnds_; ///< bytesQueued_ at the end of each unsent frame
};

} // namespace wvc
