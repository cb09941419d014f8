#pragma once
/// @file StreamServerCore.h
/// @brief Private: the network-thread half of StreamServer: accepts connections, runs the
/// two-channel handshake (token, client id + secret), routes commands to the command
/// thread and frames from the render scheduler to the rendering channels.

#include "ChannelListener.h"
#include "ClientSession.h"
#include "CommandProcessor.h"
#include "Connection.h"
#include "RenderScheduler.h"
#include "WebEndpoint.h"

#include "wvc/server/AuthFailureThrottle.h"
#include "wvc/server/ConnectionAdmission.h"
#include "wvc/server/RenderWorker.h"
#include "wvc/server/ServerConfig.h"
#include "wvc/server/ViewerStatus.h"

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

namespace wvc {

/// @brief Sessions, handshakes and routing on the network thread.
class StreamServerCore : public ConnectionEvents {
public:
    StreamServerCore(ServerConfig config, RenderWorker& worker, QObject* owner);
    ~StreamServerCore() override;

    void start();
    void stop();
    std::string address() const;
    std::uint16_t port() const;
    const std::string& token() const { return config_.token; }
    bool tls() const { return listener_->tls(); }
    std::uint16_t webPort() const { return web_ ? web_->port() : 0; }
    std::string webAddress() const { return web_ ? web_->address() : ""; }
    int clientCount() const { return static_cast<int>(clients_.size()); }
    /// Thread-safe snapshot of the connected viewers (see StreamServer::viewers).
    std::vector<ViewerStatus> viewers() const;

    void onMessage(Connection& connection, protocol::Message&& message) override;
    void onClosed(Connection& connection) override;
    void onBytesWritten(Connection& connection) override;

private:
    struct Client {
        std::shared_ptr<ClientSession> session;
        Connection* rendering = nullptr;
        Connection* command = nullptr;
    };
    /// @brief A connected viewer as the snapshot sees it (guarded by registryMutex_).
    struct RegistryEntry {
        std::shared_ptr<ClientSession> session;
        std::string peer;
        std::string name;
    };
    void acceptPending();
    /// Every endpoint's accepted socket becomes a Connection here; no ticket: refused
    /// at once as over the caps (`why`).
    void adopt(std::unique_ptr<ChannelSocket> socket,
               std::optional<ConnectionAdmission::Ticket> ticket, const std::string& why);
    void refuseOverCap(Connection& c, const std::string& why);
    /// Counts a connection refused over the caps; logs the 1st, 2nd, 4th ... of them.
    void noteOverCap(const std::string& peer, const std::string& why);
    void refuseToken(Connection& c);
    SessionSettings settingsFor(const protocol::Hello& hello) const;
    int pendingConnections() const;
    void handleHello(Connection& c, const protocol::Hello& hello);
    void handleCommandHello(Connection& c, const protocol::CommandHello& hello);
    void handleCommand(Connection& c, protocol::Command&& command);
    void endClient(std::uint32_t id, const std::string& reason);
    void deliver(std::uint32_t id, const std::vector<std::uint8_t>& bytes);
    void expectCommandChannel(std::uint32_t id);
    protocol::Welcome welcomeFor(const ClientSession& session) const;
    void log(const std::string& line) const;

    ServerConfig config_;
    RenderWorker& worker_;
    QObject* owner_;
    /// The caps and the token throttle; every endpoint of this server goes through them.
    ConnectionAdmission admission_;
    AuthFailureThrottle tokenThrottle_;
    std::uint64_t refusedOverCaps_ = 0; ///< connections refused by admission_, for the log
    std::unique_ptr<ChannelListener> listener_;
    std::unique_ptr<WebEndpoint> web_; ///< the browser viewer's port, when configured
    std::shared_ptr<RenderScheduler> scheduler_;
    std::unique_ptr<CommandProcessor> commands_;
    std::map<std::uint32_t, Client> clients_;
    std::set<Connection*> connections_;
    mutable std::mutex registryMutex_;
    std::map<std::uint32_t, RegistryEntry> registry_; ///< the same clients as clients_
    std::uint32_t nextClientId_ = 1;
    bool stopping_ = false;
};

} // namespace wvc
