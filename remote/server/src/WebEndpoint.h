#pragma once
/// @file WebEndpoint.h
/// @brief Private: the browser viewer's port (wvc-server --web-port): the page's files over
/// HTTP (or HTTPS) and WebSockets (ws/wss) that carry the protocol's two channels. Every
/// connection goes through the server's ConnectionAdmission; each WebSocket becomes a
/// Connection of the same server core, so the protocol, its limits, tokens and the viewer
/// table are those of the TCP channels.

#include "ChannelListener.h"
#include "ChannelSocket.h"

#include "wvc/server/ConnectionAdmission.h"
#include "wvc/server/ServerConfig.h"

#include <QHostAddress>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

class QTcpSocket;
class QWebSocketServer;

namespace wvc {

/// @brief HTTP + WebSocket listener handing its WebSockets to the server core.
class WebEndpoint {
public:
    /// Hands an accepted WebSocket (and its place under the caps) to the server core.
    using Adopt =
        std::function<void(std::unique_ptr<ChannelSocket>,
                           std::optional<ConnectionAdmission::Ticket>, const std::string& why)>;
    /// Logs a connection refused over the caps (peer, reason).
    using OverCap = std::function<void(const std::string&, const std::string&)>;

    /// Throws InputError when the TLS files are unusable.
    WebEndpoint(const ServerConfig& config, ConnectionAdmission& admission, QObject* owner,
                Adopt adopt, OverCap overCap);
    ~WebEndpoint();

    /// Listens on `address`:config.webPort; throws IoError when it cannot.
    void listen(const QHostAddress& address);
    void close();
    std::string address() const;
    std::uint16_t port() const;
    bool tls() const { return listener_->tls(); }
    /// The largest WebSocket message (and frame) a viewer may send: one Command.
    static std::uint64_t maxIncomingMessageBytes();

private:
    void acceptPending();
    void upgrade(QTcpSocket* socket, ConnectionAdmission::Ticket ticket);
    void acceptWebSockets();
    using PeerKey = std::pair<std::string, std::uint16_t>;
    ServerLimits limits_;
    std::uint16_t requestedPort_;
    ConnectionAdmission& admission_;
    QObject* owner_;
    Adopt adopt_;
    OverCap overCap_;
    std::unique_ptr<ChannelListener> listener_;
    std::unique_ptr<QWebSocketServer> webSockets_;
    /// Places under the caps of the connections in their WebSocket handshake, by peer.
    std::map<PeerKey, ConnectionAdmission::Ticket> upgrading_;
};

} // namespace wvc
