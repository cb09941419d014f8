#pragma once
/// @file Connection.h
/// @brief Private: one accepted TCP (or TLS) connection on the network thread: incremental
/// parsing with the protocol's limits, handshake and idle timeouts, a message rate limit,
/// and closing with a logged reason.

#include "wvc/protocol/MessageParser.h"
#include "wvc/server/ServerConfig.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <functional>
#include <string>

class QTcpSocket;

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

    Connection(QTcpSocket* socket, const ServerLimits& limits, ConnectionEvents& events,
               std::function<void(const std::string&)> log);

    void send(const protocol::Message& message);
    void sendBytes(const std::vector<std::uint8_t>& bytes);
    /// Sends a Refusal, logs the reason and closes.
    void refuse(protocol::RefusalReason reason, const std::string& text);
    /// Logs the reason and closes (pending output is flushed for a moment first).
    void close(const std::string& reason);

    bool isClosed() const { return closed_; }
    Role role() const { return role_; }
    std::uint32_t clientId() const { return clientId_; }
    /// The handshake is done: this connection now belongs to client `id`.
    void attach(Role role, std::uint32_t id);
    /// "ADDR:PORT" of the peer.
    const std::string& peer() const { return peer_; }
    /// Bytes written to the socket and not yet sent.
    std::int64_t unsentBytes() const;

private:
    void readAvailable();
    void shutdownWrite();
    bool withinRate();
    QTcpSocket* socket_;
    ServerLimits limits_;
    ConnectionEvents& events_;
    std::function<void(const std::string&)> log_;
    protocol::MessageParser parser_{protocol::Sender::Client};
    QTimer handshakeTimer_;
    QTimer idleTimer_;
    QElapsedTimer rateWindow_;
    int messagesInWindow_ = 0;
    Role role_ = Role::Pending;
    std::uint32_t clientId_ = 0;
    bool closed_ = false;
    bool writeShutDown_ = false;
    std::string peer_;
};

} // namespace wvc
