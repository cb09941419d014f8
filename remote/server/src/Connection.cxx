#include "Connection.h"

#include "wvc/protocol/MessageEncoder.h"

#include <QHostAddress>
#include <QSslSocket>
#include <QTcpSocket>

#include <sys/socket.h>

namespace wvc {

namespace {
constexpr qint64 kReadChunk = 64 * 1024;
constexpr int kCloseGraceMs = 1000;
} // namespace

Connection::Connection(QTcpSocket* socket, const ServerLimits& limits, ConnectionEvents& events,
                       std::function<void(const std::string&)> log)
    : socket_(socket), limits_(limits), events_(events), log_(std::move(log)) {
    socket_->setParent(this);
    socket_->setReadBufferSize(1 << 20);
    peer_ =
        socket_->peerAddress().toString().toStdString() + ":" + std::to_string(socket_->peerPort());
    handshakeTimer_.setSingleShot(true);
    idleTimer_.setSingleShot(true);
    connect(&handshakeTimer_, &QTimer::timeout, this, [this] {
        refuse(protocol::RefusalReason::Timeout, "no hello within the handshake timeout");
    });
    connect(&idleTimer_, &QTimer::timeout, this, [this] { close("idle timeout"); });
    connect(socket_, &QTcpSocket::readyRead, this, [this] { readAvailable(); });
    connect(socket_, &QTcpSocket::bytesWritten, this, [this] {
        if (closed_)
            return;
        idleTimer_.start(limits_.idleTimeoutMs); // frames going out count as activity
        events_.onBytesWritten(*this);
    });
    connect(socket_, &QTcpSocket::disconnected, this, [this] {
        close("peer closed the connection");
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

void Connection::sendBytes(const std::vector<std::uint8_t>& bytes) {
    if (closed_)
        return;
    socket_->write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
}

void Connection::refuse(protocol::RefusalReason reason, const std::string& text) {
    if (closed_)
        return;
    send(protocol::Refusal{reason, text.substr(0, protocol::kMaxTextBytes)});
    close(std::string("refused (") + protocol::refusalReasonName(reason) + "): " + text);
}

void Connection::close(const std::string& reason) {
    if (closed_)
        return;
    closed_ = true;
    handshakeTimer_.stop();
    idleTimer_.stop();
    if (log_) {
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
    if (closed_) {
        socket_->readAll(); // draining during a lingering close
        return;
    }
    char chunk[kReadChunk];
    while (!closed_ && socket_->bytesAvailable() > 0) {
        const qint64 n = socket_->read(chunk, kReadChunk);
        if (n <= 0)
            break;
        idleTimer_.start(limits_.idleTimeoutMs);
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
