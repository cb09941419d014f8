#include "Connection.h"

#include "wvc/protocol/MessageEncoder.h"

#include <algorithm>

namespace wvc {

namespace {
constexpr qint64 kReadChunk = 64 * 1024;
constexpr int kCloseGraceMs = 1000;
} // namespace

Connection::Connection(std::unique_ptr<ChannelSocket> socket, const ServerLimits& limits,
                       ConnectionEvents& events, std::function<void(const std::string&)> log,
                       ConnectionAdmission::Ticket ticket)
    : socket_(std::move(socket)), limits_(limits), events_(events), log_(std::move(log)),
      ticket_(std::move(ticket)) {
    socket_->object()->setParent(this);
    peerAddress_ = socket_->peerAddress();
    peer_ = peerAddress_ + ":" + std::to_string(socket_->peerPort());
    handshakeTimer_.setSingleShot(true);
    idleTimer_.setSingleShot(true);
    stallTimer_.setSingleShot(true);
    connect(&handshakeTimer_, &QTimer::timeout, this, [this] {
        refuse(protocol::RefusalReason::Timeout, "no hello within the handshake timeout");
    });
    connect(&idleTimer_, &QTimer::timeout, this, [this] { close("idle timeout"); });
    connect(&stallTimer_, &QTimer::timeout, this, [this] {
        close("the peer took none of " + std::to_string(socket_->bytesToWrite()) +
              " unsent bytes for " + std::to_string(limits_.stalledSendTimeoutMs / 1000) +
              " s (not reading, or gone)");
    });
    ChannelSocket::Events watched;
    watched.readable = [this] { readAvailable(); };
    watched.progressed = [this] { onBytesWritten(); };
    watched.gone = [this] {
        // One that goes before sending a byte (a load balancer's health check, a port scan)
        // is not worth a log line; the caps count it all the same.
        close("peer closed the connection", role_ != Role::Pending || bytesReceived_ > 0);
        deleteLater();
    };
    socket_->watch(std::move(watched));
    handshakeTimer_.start(limits_.handshakeTimeoutMs);
    idleTimer_.start(limits_.idleTimeoutMs);
    rateWindow_.start();
    if (socket_->bytesAvailable() > 0)
        QTimer::singleShot(0, this, [this] { readAvailable(); });
}

void Connection::attach(Role role, std::uint32_t id) {
    role_ = role;
    clientId_ = id;
    handshakeTimer_.stop();
}

std::int64_t Connection::unsentBytes() const {
    return closed_ ? 0 : socket_->bytesToWrite();
}

void Connection::send(const protocol::Message& message) {
    sendBytes(protocol::MessageEncoder::encode(message));
}

void Connection::sendBytes(const std::vector<std::uint8_t>& bytes, bool frame) {
    if (closed_)
        return;
    bytesQueued_ += socket_->write(bytes.data(), bytes.size());
    if (frame)
        frameEnds_.push_back(bytesQueued_);
    if (!stallTimer_.isActive() && limits_.stalledSendTimeoutMs > 0 && socket_->bytesToWrite() > 0)
        stallTimer_.start(limits_.stalledSendTimeoutMs);
}

void Connection::onBytesWritten() {
    if (closed_)
        return;
    // What the socket no longer holds was taken: exact for TCP, and for a WebSocket it also
    // stays right across the frames the transport sends of its own (pongs, its handshake).
    bytesTaken_ = std::max(bytesTaken_, bytesQueued_ - socket_->bytesToWrite());
    while (!frameEnds_.empty() && frameEnds_.front() <= bytesTaken_)
        frameEnds_.pop_front();
    idleTimer_.start(limits_.idleTimeoutMs); // frames going out count as activity
    if (socket_->bytesToWrite() > 0 && limits_.stalledSendTimeoutMs > 0)
        stallTimer_.start(limits_.stalledSendTimeoutMs); // progress: the clock starts again
    else
        stallTimer_.stop();
    events_.onBytesWritten(*this);
}

void Connection::refuse(protocol::RefusalReason reason, const std::string& text, bool logIt) {
    if (closed_)
        return;
    send(protocol::Refusal{reason, text.substr(0, protocol::kMaxTextBytes)});
    close(std::string("refused (") + protocol::refusalReasonName(reason) + "): " + text, logIt);
}

void Connection::refuseAfter(int delayMs, protocol::RefusalReason reason, const std::string& text,
                             bool logIt) {
    if (closed_ || refusing_)
        return;
    if (delayMs <= 0)
        return refuse(reason, text, logIt);
    refusing_ = true;
    handshakeTimer_.stop();
    QTimer::singleShot(delayMs, this, [this, reason, text, logIt] { refuse(reason, text, logIt); });
}

void Connection::close(const std::string& reason, bool logIt) {
    if (closed_)
        return;
    closed_ = true;
    handshakeTimer_.stop();
    idleTimer_.stop();
    stallTimer_.stop();
    if (log_ && logIt) {
        const std::string who =
            clientId_ ? " (client " + std::to_string(clientId_) + ")" : std::string();
        log_("connection " + peer_ + who + " closed: " + reason);
    }
    socket_->closeGracefully();
    QTimer::singleShot(kCloseGraceMs, this, [this] {
        socket_->abort();
        deleteLater();
    });
    events_.onClosed(*this);
}

bool Connection::withinRate() {
    if (rateWindow_.elapsed() >= 1000) {
        rateWindow_.restart();
        messagesInWindow_ = 0;
    }
    return ++messagesInWindow_ <= limits_.maxMessagesPerSecond;
}

void Connection::readAvailable() {
    if (closed_ || refusing_) {
        socket_->discardInput(); // draining during a lingering close or a held refusal
        return;
    }
    char chunk[kReadChunk];
    while (!closed_ && socket_->bytesAvailable() > 0) {
        const qint64 n = socket_->read(chunk, kReadChunk);
        if (n <= 0)
            break;
        idleTimer_.start(limits_.idleTimeoutMs);
        bytesReceived_ += n;
        protocol::ParseResult result =
            parser_.feed(reinterpret_cast<const std::uint8_t*>(chunk), static_cast<size_t>(n));
        for (protocol::Message& message : result.messages) {
            if (closed_)
                return;
            if (!withinRate()) {
                refuse(protocol::RefusalReason::Flood,
                       "more than " + std::to_string(limits_.maxMessagesPerSecond) +
                           " messages per second");
                return;
            }
            events_.onMessage(*this, std::move(message));
        }
        if (result.error && !closed_) {
            refuse(protocol::RefusalReason::ProtocolViolation,
                   std::string(protocol::parseErrorName(result.error->code)) + ": " +
                       result.error->detail);
            return;
        }
    }
}

} // namespace wvc
