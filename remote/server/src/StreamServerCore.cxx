#include "StreamServerCore.h"

#include "TcpChannelSocket.h"

#include "wvc/core/Error.h"

#include <QHostAddress>
#include <QMetaObject>
#include <QRandomGenerator>
#include <QTcpSocket>
#include <QTimer>

#include <iostream>

namespace wvc {

using protocol::RefusalReason;

namespace {

std::string randomToken() {
    static const char* hex = "0123456789abcdef";
    std::string token;
    for (int i = 0; i < 32; ++i)
        token += hex[QRandomGenerator::system()->bounded(16)];
    return token;
}

} // namespace

StreamServerCore::StreamServerCore(ServerConfig config, RenderWorker& worker, QObject* owner)
    : config_(std::move(config)), worker_(worker), owner_(owner),
      admission_(config_.limits.admission), tokenThrottle_(config_.limits.authThrottle) {
    if (config_.token.empty())
        config_.token = randomToken();
    if (config_.token.size() > protocol::kMaxTokenBytes)
        throw InputError("the access token is longer than 256 bytes");
    if (config_.viewerDefaults.codec && *config_.viewerDefaults.codec >= protocol::kCodecCount)
        throw InputError("unknown default codec " +
                         std::to_string(int(*config_.viewerDefaults.codec)));
    if (config_.viewerDefaults.sizeMode && *config_.viewerDefaults.sizeMode > 2)
        throw InputError("unknown default frame size mode " +
                         std::to_string(int(*config_.viewerDefaults.sizeMode)));
    if (!config_.log)
        config_.log = [](const std::string& line) {
            std::cerr << "wvc-server: " << line << std::endl;
        };
    listener_ = std::make_unique<ChannelListener>(config_.tlsCertPath, config_.tlsKeyPath);
    QObject* target = owner_;
    scheduler_ =
        std::make_shared<RenderScheduler>(worker_, [this, target](std::uint32_t id, auto bytes) {
            QMetaObject::invokeMethod(
                target, [this, id, bytes] { deliver(id, *bytes); }, Qt::QueuedConnection);
        });
    RenderWorker* renderer = &worker_;
    commands_ = std::make_unique<CommandProcessor>(
        worker_.stops(), config_.limits.maxPendingFrames, scheduler_,
        [renderer](const NavigationState& from) { return renderer->missedRegionView(from); },
        config_.onBookmark);
    QObject::connect(listener_.get(), &QTcpServer::newConnection, owner_,
                     [this] { acceptPending(); });
    if (config_.webPort)
        web_ = std::make_unique<WebEndpoint>(
            config_, admission_, owner_,
            [this](std::unique_ptr<ChannelSocket> socket,
                   std::optional<ConnectionAdmission::Ticket> ticket,
                   const std::string& why) { adopt(std::move(socket), std::move(ticket), why); },
            [this](const std::string& peer, const std::string& why) { noteOverCap(peer, why); });
}

StreamServerCore::~StreamServerCore() {
    stop();
    scheduler_->shutdown();
    commands_.reset();
}

void StreamServerCore::start() {
    QHostAddress address;
    if (config_.listenAddress == "localhost")
        address = QHostAddress::LocalHost;
    else if (!address.setAddress(QString::fromStdString(config_.listenAddress)))
        throw InputError("not an IP address to listen on: " + config_.listenAddress);
    if (!listener_->listen(address, config_.port))
        throw IoError("cannot listen on " + config_.listenAddress + ":" +
                      std::to_string(config_.port) + ": " + listener_->errorString().toStdString());
    if (web_) {
        try {
            web_->listen(address);
        } catch (...) {
            listener_->close();
            throw;
        }
    }
    log("listening on " + this->address() + ":" + std::to_string(port()) + (tls() ? " (TLS)" : "") +
        ", " + std::to_string(worker_.cameraCount()) + " cameras");
    if (web_)
        log("web viewer on port " + std::to_string(web_->port()) +
            (tls() ? " (https, wss)" : " (http, ws)"));
}

void StreamServerCore::stop() {
    stopping_ = true;
    listener_->close();
    if (web_)
        web_->close();
    while (!clients_.empty())
        endClient(clients_.begin()->first, "server shutting down");
    for (Connection* c : std::set<Connection*>(connections_))
        c->refuse(RefusalReason::ShuttingDown, "server shutting down");
}

std::string StreamServerCore::address() const {
    return listener_->serverAddress().toString().toStdString();
}

std::uint16_t StreamServerCore::port() const {
    return listener_->serverPort();
}

void StreamServerCore::log(const std::string& line) const {
    config_.log(line);
}

int StreamServerCore::pendingConnections() const {
    int count = 0;
    for (const Connection* c : connections_)
        count += c->role() == Connection::Role::Pending ? 1 : 0;
    return count;
}

void StreamServerCore::acceptPending() {
    while (QTcpSocket* socket = listener_->nextPendingConnection()) {
        std::string why;
        std::optional<ConnectionAdmission::Ticket> ticket =
            admission_.admit(peerAddressOf(*socket), &why);
        adopt(std::make_unique<TcpChannelSocket>(socket, config_.limits), std::move(ticket), why);
    }
}

void StreamServerCore::adopt(std::unique_ptr<ChannelSocket> socket,
                             std::optional<ConnectionAdmission::Ticket> ticket,
                             const std::string& why) {
    auto* connection = new Connection(std::move(socket), config_.limits, *this, config_.log,
                                      ticket ? std::move(*ticket) : ConnectionAdmission::Ticket{});
    connection->setParent(owner_);
    connections_.insert(connection);
    if (stopping_)
        connection->refuse(RefusalReason::ShuttingDown, "server shutting down");
    else if (!ticket)
        refuseOverCap(*connection, why);
    else if (pendingConnections() > config_.limits.maxPendingConnections)
        refuseOverCap(*connection, "too many connections in handshake");
}

void StreamServerCore::noteOverCap(const std::string& peer, const std::string& why) {
    // A connection flood must not flood the log as well: the 1st, 2nd, 4th, 8th ... refusal.
    ++refusedOverCaps_;
    const bool logIt = (refusedOverCaps_ & (refusedOverCaps_ - 1)) == 0;
    if (logIt)
        log("refused " + std::to_string(refusedOverCaps_) + " connection(s) over the caps so " +
            "far; the last from " + peer + ": " + why);
}

void StreamServerCore::refuseOverCap(Connection& c, const std::string& why) {
    noteOverCap(c.peer(), why);
    c.refuse(RefusalReason::ServerFull, why, false);
}

void StreamServerCore::onMessage(Connection& c, protocol::Message&& message) {
    if (std::holds_alternative<protocol::KeepAlive>(message))
        return;
    if (c.role() == Connection::Role::Pending) {
        if (const auto* hello = std::get_if<protocol::Hello>(&message))
            handleHello(c, *hello);
        else if (const auto* ch = std::get_if<protocol::CommandHello>(&message))
            handleCommandHello(c, *ch);
        else
            c.refuse(RefusalReason::ProtocolViolation,
                     std::string("expected a hello, got ") +
                         protocol::messageTypeName(
                             static_cast<std::uint16_t>(protocol::messageTypeOf(message))));
        return;
    }
    auto* command = std::get_if<protocol::Command>(&message);
    if (c.role() == Connection::Role::Command && command) {
        handleCommand(c, std::move(*command));
        return;
    }
    const std::string type =
        protocol::messageTypeName(static_cast<std::uint16_t>(protocol::messageTypeOf(message)));
    c.refuse(RefusalReason::ProtocolViolation,
             type + " not allowed on the " +
                 (c.role() == Connection::Role::Rendering ? "rendering" : "command") + " channel");
}

} // namespace wvc
