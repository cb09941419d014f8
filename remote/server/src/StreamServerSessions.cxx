// StreamServerCore, second part: handshakes, commands, delivery, closing.
#include "StreamServerCore.h"

#include <QRandomGenerator>
#include <QTimer>

namespace wvc {

using protocol::RefusalReason;

namespace {
template <class A, class B> bool sameBytes(const A& a, const B& b) {
    if (a.size() != b.size())
        return false;
    unsigned diff = 0; // constant time: no early exit
    for (std::size_t i = 0; i < a.size(); ++i)
        diff |= static_cast<unsigned>(static_cast<std::uint8_t>(a[i]) ^
                                      static_cast<std::uint8_t>(b[i]));
    return diff == 0;
}

/// Client-chosen text made safe for a one-line log: printable ASCII only, at most 64 bytes.
std::string printable(const std::string& text) {
    std::string out;
    for (char ch : text.substr(0, 64))
        out += (ch >= 0x20 && ch < 0x7f) ? ch : '?';
    return out;
}

protocol::Secret newSecret() {
    protocol::Secret secret{};
    for (std::uint8_t& b : secret)
        b = static_cast<std::uint8_t>(QRandomGenerator::system()->bounded(256));
    return secret;
}
} // namespace

protocol::Welcome StreamServerCore::welcomeFor(const ClientSession& session) const {
    protocol::Welcome w;
    w.clientId = session.id();
    w.secret = session.secret();
    w.cameraCount = static_cast<std::uint32_t>(worker_.cameraCount());
    w.cameraIndex = 0;
    w.studyName = config_.study.name.substr(0, protocol::kMaxTextBytes);
    w.dims = config_.study.dims;
    w.spacingMm = config_.study.spacingMm;
    w.centerlineLengthMm = config_.study.centerlineLengthMm;
    w.serverName = config_.serverName.substr(0, protocol::kMaxTextBytes);
    return w;
}

void StreamServerCore::refuseToken(Connection& c) {
    const AuthFailureThrottle::Verdict verdict = tokenThrottle_.recordFailure(c.peerAddress());
    if (verdict.log)
        log(AuthFailureThrottle::describe(c.peerAddress(), verdict));
    // Held refusals count against the caps, so guessing in a loop gets nowhere fast.
    c.refuseAfter(static_cast<int>(verdict.delay.count()), RefusalReason::BadToken,
                  "wrong access token", verdict.log);
}

void StreamServerCore::handleHello(Connection& c, const protocol::Hello& hello) {
    if (!sameBytes(hello.token, config_.token)) {
        refuseToken(c);
        return;
    }
    tokenThrottle_.recordSuccess(c.peerAddress());
    if (hello.protocolVersion != protocol::kProtocolVersion) {
        c.refuse(RefusalReason::VersionMismatch,
                 "protocol version " + std::to_string(hello.protocolVersion) + " unsupported");
        return;
    }
    if (static_cast<int>(clients_.size()) >= config_.limits.maxClients) {
        c.refuse(RefusalReason::ServerFull, "too many clients");
        return;
    }
    const std::uint32_t id = nextClientId_++;
    const SessionSettings settings = settingsFor(hello);
    auto session = std::make_shared<ClientSession>(id, newSecret(), settings, NavigationState{},
                                                   config_.limits, hello.features);
    clients_[id] = Client{session, &c, nullptr};
    {
        std::lock_guard<std::mutex> lock(registryMutex_);
        registry_[id] = RegistryEntry{session, c.peer(), printable(hello.clientName)};
    }
    c.attach(Connection::Role::Rendering, id);
    c.send(welcomeFor(*session));
    scheduler_->add(session);
    log("client " + std::to_string(id) + " connected from " + c.peer() + " (" +
        protocol::codecWireName(settings.codec) + ", " +
        protocol::frameSizeModeName(settings.sizeMode) + ", name '" + printable(hello.clientName) +
        "'" + (session->wantsReading() ? ", reading status" : "") + ")");
    expectCommandChannel(id);
}

SessionSettings StreamServerCore::settingsFor(const protocol::Hello& hello) const {
    SessionSettings settings{hello.sizeMode, hello.codec, hello.quality, hello.mainView,
                             hello.seriesLength};
    if (config_.viewerDefaults.codec)
        settings.codec = *config_.viewerDefaults.codec;
    if (config_.viewerDefaults.sizeMode)
        settings.sizeMode = static_cast<protocol::FrameSizeMode>(*config_.viewerDefaults.sizeMode);
    return settings;
}

std::vector<ViewerStatus> StreamServerCore::viewers() const {
    std::vector<RegistryEntry> entries;
    std::vector<std::uint32_t> ids;
    {
        std::lock_guard<std::mutex> lock(registryMutex_);
        for (const auto& [id, entry] : registry_) {
            ids.push_back(id);
            entries.push_back(entry);
        }
    }
    std::vector<ViewerStatus> out;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        ViewerStatus v;
        v.clientId = ids[i];
        v.peer = entries[i].peer;
        v.name = entries[i].name;
        const SessionSettings settings =
            entries[i].session->withState([](SessionState& s) { return s.settings; });
        v.codec = settings.codec;
        v.codecName = protocol::codecWireName(settings.codec);
        v.sizeMode = protocol::frameSizeModeName(settings.sizeMode);
        const ViewerTraffic::Summary traffic = entries[i].session->traffic.summary();
        v.frameWidth = traffic.width;
        v.frameHeight = traffic.height;
        v.framesSent = traffic.frames;
        v.framesPerSecond = traffic.framesPerSecond;
        v.bytesPerFrame = traffic.bytesPerFrame;
        out.push_back(std::move(v));
    }
    return out;
}

void StreamServerCore::expectCommandChannel(std::uint32_t id) {
    QTimer::singleShot(config_.limits.handshakeTimeoutMs, owner_, [this, id] {
        const auto it = clients_.find(id);
        if (it != clients_.end() && !it->second.command) {
            it->second.rendering->refuse(RefusalReason::Timeout,
                                         "no command channel within the handshake timeout");
        }
    });
}

void StreamServerCore::handleCommandHello(Connection& c, const protocol::CommandHello& hello) {
    const auto it = clients_.find(hello.clientId);
    if (it == clients_.end()) {
        c.refuse(RefusalReason::UnknownClient,
                 "unknown client id " + std::to_string(hello.clientId));
        return;
    }
    if (!sameBytes(hello.secret, it->second.session->secret())) {
        c.refuse(RefusalReason::UnknownClient,
                 "wrong secret for client " + std::to_string(hello.clientId));
        return;
    }
    if (it->second.command) {
        c.refuse(RefusalReason::UnknownClient,
                 "client " + std::to_string(hello.clientId) + " already has a command channel");
        return;
    }
    it->second.command = &c;
    c.attach(Connection::Role::Command, hello.clientId);
    c.send(protocol::CommandWelcome{hello.clientId});
    log("client " + std::to_string(hello.clientId) + " command channel from " + c.peer());
}

void StreamServerCore::handleCommand(Connection& c, protocol::Command&& command) {
    const auto it = clients_.find(c.clientId());
    if (it == clients_.end())
        return;
    if (command.kind == protocol::CommandKind::Goodbye) {
        endClient(c.clientId(), "goodbye");
        return;
    }
    const std::shared_ptr<ClientSession> session = it->second.session;
    // Results queue up while a client does not read; bound them as well as the commands.
    const std::size_t outputLimit = static_cast<std::size_t>(config_.limits.maxPendingFrames) +
                                    static_cast<std::size_t>(config_.limits.maxQueuedCommands);
    const std::size_t queuedOutput =
        session->withState([](SessionState& s) { return s.jobs.size(); });
    if (queuedOutput >= outputLimit) {
        c.refuse(RefusalReason::Flood, "more than " + std::to_string(outputLimit) +
                                           " results waiting for a client that does not read");
        return;
    }
    if (session->queuedCommands.load() >= config_.limits.maxQueuedCommands) {
        c.refuse(RefusalReason::Flood, "more than " +
                                           std::to_string(config_.limits.maxQueuedCommands) +
                                           " commands queued");
        return;
    }
    commands_->submit(session, std::move(command));
}

void StreamServerCore::endClient(std::uint32_t id, const std::string& reason) {
    const auto it = clients_.find(id);
    if (it == clients_.end())
        return;
    const Client client = it->second;
    clients_.erase(it);
    {
        std::lock_guard<std::mutex> lock(registryMutex_);
        registry_.erase(id);
    }
    client.session->closed.store(true);
    scheduler_->prune();
    for (Connection* c : {client.rendering, client.command}) {
        if (c && !c->isClosed()) {
            if (stopping_)
                c->refuse(RefusalReason::ShuttingDown, reason);
            else
                c->close(reason);
        }
    }
    log("client " + std::to_string(id) + " ended: " + reason);
}

void StreamServerCore::onClosed(Connection& c) {
    connections_.erase(&c);
    if (c.clientId() != 0)
        endClient(
            c.clientId(),
            "its " +
                std::string(c.role() == Connection::Role::Rendering ? "rendering" : "command") +
                " channel closed");
}

void StreamServerCore::deliver(std::uint32_t id, const std::vector<std::uint8_t>& bytes) {
    const auto it = clients_.find(id);
    if (it == clients_.end())
        return;
    ClientSession& session = *it->second.session;
    Connection* rendering = it->second.rendering;
    const bool frame = bytes.size() >= protocol::kHeaderSize &&
                       bytes[6] == static_cast<std::uint8_t>(protocol::MessageType::Frame);
    rendering->sendBytes(bytes, frame);
    session.socketBacklog.store(rendering->unsentBytes());
    session.socketFrames.store(rendering->unsentFrames());
    session.inFlightBytes -= static_cast<std::int64_t>(bytes.size());
    if (frame)
        --session.inFlightFrames;
}

void StreamServerCore::onBytesWritten(Connection& c) {
    if (c.role() != Connection::Role::Rendering)
        return;
    const auto it = clients_.find(c.clientId());
    if (it == clients_.end())
        return;
    ClientSession& session = *it->second.session;
    session.socketBacklog.store(c.unsentBytes());
    session.socketFrames.store(c.unsentFrames());
    if (!session.backpressured())
        scheduler_->wake();
}

} // namespace wvc
