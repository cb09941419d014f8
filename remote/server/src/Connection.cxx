#include "Connection.h"

#include "wvc/protocol/MessageEncoder.h"

#include <QHostAddress>
#include <QSslSocket>
#include <QTcpSocket>

#include <algorithm>

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

namespace wvc {

namespace {
constexpr qint64 kReadChunk = 64 * 1024;
constexpr int kCloseGraceMs = 1000;
} // namespace

std::string peerAddressOf(const QTcpSocket& socket) {
    const QHostAddress address = socket.peerAddress();
    bool mapped = false;
    const quint32 v4 = address.toIPv4Address(&mapped);
    return (mapped ? QHostAddress(v4) : address).toString().toStdString();
}

void setDeadPeerDetection(qintptr descriptor, int deadPeerMs) {
    if (descriptor < 0 || deadPeerMs <= 0)
        return;
    const int fd = static_cast<int>(descriptor);
    const int on = 1;
    const int idleS = std::max(1, deadPeerMs / 2000);     // first probe after half the time
    const int intervalS = std::max(1, deadPeerMs / 6000); // then three probes
    const int probes = 3;
    const unsigned userTimeout = static_cast<unsigned>(deadPeerMs);
    ::setsockopt(fd, SOL_SOCKET, SO_KEEPALIVE, &on, sizeof on);
    ::setsockopt(fd, IPPROTO_TCP, TCP_KEEPIDLE, &idleS, sizeof idleS);
    ::setsockopt(fd, IPPROTO_TCP, TCP_KEEPINTVL, &intervalS, sizeof intervalS);
    ::setsockopt(fd, IPPROTO_TCP, TCP_KEEPCNT, &probes, sizeof probes);
    ::setsockopt(fd, IPPROTO_TCP, TCP_USER_TIMEOUT, &userTimeout, sizeof userTimeout);
}

Connection::Connection(QTcpSocket* socket, const ServerLimits& limits, ConnectionEvents& events,
                       std::function<void(const std::string&)> log,
                       ConnectionAdmission::Ticket ticket)
    : socket_(socket), limits_(limits), events_(events), log_(std::move(log)),
      ticket_(std::move(ticket)) {
    socket_->setParent(this);
    socket_->setReadBufferSize(1 << 20);
    peerAddress_ = peerAddressOf(*socket_);
    peer_ = peerAddress_ + ":" + std::to_string(socket_->peerPort());
    setDeadPeerDetection(socket_->socketDescriptor(), limits_.tcpDeadPeerMs);
    if (limits_.socketSendBufferBytes > 0)
        socket_->setSocketOption(QAbstractSocket::SendBufferSizeSocketOption,
                                 limits_.socketSendBufferBytes);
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
    connect(socket_, &QTcpSocket::readyRead, this, [this] { readAvailable(); });
    connect(socket_, &QTcpSocket::bytesWritten, this,
            [this](qint64 bytes) { onBytesWritten(bytes); });
    connect(socket_, &QTcpSocket::disconnected, this, [this] {
        // One that goes before sending a byte (a load balancer's health check, a port scan)
        // is not worth a log line; the caps count it all the same.
        close("peer closed the connection", role_ != Role::Pending || bytesReceived_ > 0);
        deleteLater();
    });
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
    socket_->write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
    bytesQueued_ += static_cast<std::int64_t>(bytes.size());
    if (frame)
        frameEnds_.push_back(bytesQueued_);
    if (!stallTimer_.isActive() && limits_.stalledSendTimeoutMs > 0 && socket_->bytesToWrite() > 0)
        stallTimer_.start(limits_.stalledSendTimeoutMs);
}

void Connection::onBytesWritten(qint64 bytes) {
    if (closed_)
        return;
    bytesTaken_ += bytes;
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
    // Lingering close: send what is queued (a Refusal), then FIN, and drain what the peer
    // still sends for a moment, so that its unread data never turns our close into a reset
    // that would discard the Refusal before the peer reads it.
    // TLS keeps its own buffers below bytesToWrite(): close it the ordinary way.
    if (qobject_cast<QSslSocket*>(socket_))
        socket_->disconnectFromHost();
    else if (socket_->bytesToWrite() == 0)
        shutdownWrite();
    else
        connect(socket_, &QTcpSocket::bytesWritten, this, [this] {
            if (socket_->bytesToWrite() == 0)
                shutdownWrite();
        });
    QTimer::singleShot(kCloseGraceMs, this, [this] {
        socket_->abort();
        deleteLater();
    });
    events_.onClosed(*this);
}

void Connection::shutdownWrite() {
    if (writeShutDown_)
        return;
    writeShutDown_ = true;
    const qintptr fd = socket_->socketDescriptor();
    if (fd >= 0)
        ::shutdown(static_cast<int>(fd), SHUT_WR);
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
        socket_->readAll(); // draining during a lingering close or a held refusal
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
