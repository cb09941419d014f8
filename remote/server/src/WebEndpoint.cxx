#include "WebEndpoint.h"

#include "HttpExchange.h"
#include "TcpChannelSocket.h"
#include "WebChannelSocket.h"
#include "WebFiles.h"

#include "wvc/core/Error.h"
#include "wvc/protocol/Wire.h"

#include <QTcpSocket>
#include <QWebSocket>
#include <QWebSocketServer>

namespace wvc {

WebEndpoint::WebEndpoint(const ServerConfig& config, ConnectionAdmission& admission, QObject* owner,
                         Adopt adopt, OverCap overCap)
    : limits_(config.limits), requestedPort_(config.webPort.value_or(0)), admission_(admission),
      owner_(owner), adopt_(std::move(adopt)), overCap_(std::move(overCap)),
      listener_(std::make_unique<ChannelListener>(config.tlsCertPath, config.tlsKeyPath)),
      webSockets_(std::make_unique<QWebSocketServer>(QString::fromStdString(config.serverName),
                                                     QWebSocketServer::NonSecureMode)) {
    // TLS, when on, is already under the HTTP request (ChannelListener): the WebSocket
    // server sees decrypted bytes, so wss is this same NonSecureMode server.
    webSockets_->setHandshakeTimeout(limits_.handshakeTimeoutMs);
    QObject::connect(listener_.get(), &QTcpServer::newConnection, owner_,
                     [this] { acceptPending(); });
    QObject::connect(webSockets_.get(), &QWebSocketServer::newConnection, owner_,
                     [this] { acceptWebSockets(); });
}

WebEndpoint::~WebEndpoint() {
    close();
}

std::uint64_t WebEndpoint::maxIncomingMessageBytes() {
    return protocol::kHeaderSize + protocol::kMaxCommandPayload;
}

void WebEndpoint::listen(const QHostAddress& address) {
    if (!listener_->listen(address, requestedPort_))
        throw IoError("cannot listen on " + address.toString().toStdString() + ":" +
                      std::to_string(requestedPort_) +
                      " for the web viewer: " + listener_->errorString().toStdString());
}

void WebEndpoint::close() {
    listener_->close();
    webSockets_->close();
}

std::string WebEndpoint::address() const {
    return listener_->serverAddress().toString().toStdString();
}

std::uint16_t WebEndpoint::port() const {
    return listener_->serverPort();
}

void WebEndpoint::acceptPending() {
    while (QTcpSocket* socket = listener_->nextPendingConnection()) {
        const std::string peer = peerAddressOf(*socket);
        std::string why;
        std::optional<ConnectionAdmission::Ticket> ticket = admission_.admit(peer, &why);
        if (!ticket) {
            overCap_(peer + ":" + std::to_string(socket->peerPort()), why);
            socket->setParent(nullptr);
            HttpExchange::answerAndClose(socket, WebFiles::error(503, "Service Unavailable", why));
            continue;
        }
        applySocketLimits(*socket, limits_);
        new HttpExchange(
            socket, std::move(*ticket), limits_.handshakeTimeoutMs,
            [this](QTcpSocket* s, ConnectionAdmission::Ticket t) { upgrade(s, std::move(t)); },
            owner_);
    }
}

void WebEndpoint::upgrade(QTcpSocket* socket, ConnectionAdmission::Ticket ticket) {
    const PeerKey key{peerAddressOf(*socket), socket->peerPort()};
    upgrading_[key] = std::move(ticket);
    // A handshake that fails (or times out) ends with the socket: its place goes with it.
    QObject::connect(socket, &QObject::destroyed, webSockets_.get(),
                     [this, key] { upgrading_.erase(key); });
    webSockets_->handleConnection(socket);
}

void WebEndpoint::acceptWebSockets() {
    while (QWebSocket* socket = webSockets_->nextPendingConnection()) {
        const PeerKey key{addressText(socket->peerAddress()), socket->peerPort()};
        std::optional<ConnectionAdmission::Ticket> ticket;
        std::string why = "no place under the caps";
        const auto it = upgrading_.find(key);
        if (it != upgrading_.end()) {
            ticket = std::move(it->second);
            upgrading_.erase(it);
        } else {
            ticket = admission_.admit(key.first, &why);
        }
        adopt_(std::make_unique<WebChannelSocket>(socket, maxIncomingMessageBytes()),
               std::move(ticket), why);
    }
}

} // namespace wvc
