#include "HttpExchange.h"

#include "WebFiles.h"

#include <QTcpSocket>

namespace wvc {

namespace {
constexpr int kCloseGraceMs = 2000;
}

HttpExchange::HttpExchange(QTcpSocket* socket, ConnectionAdmission::Ticket ticket, int timeoutMs,
                           Upgrade upgrade, QObject* parent)
    : QObject(parent), socket_(socket), ticket_(std::move(ticket)), upgrade_(std::move(upgrade)) {
    socket_->setParent(this);
    timeout_.setSingleShot(true);
    connect(&timeout_, &QTimer::timeout, this, [this] {
        answer(WebFiles::error(408, "Request Timeout", "no request within the handshake timeout"));
    });
    connect(socket_, &QTcpSocket::readyRead, this, [this] { readHead(); });
    connect(socket_, &QTcpSocket::disconnected, this, [this] { deleteLater(); });
    timeout_.start(timeoutMs);
    if (socket_->bytesAvailable() > 0)
        QTimer::singleShot(0, this, [this] { readHead(); });
}

void HttpExchange::answerAndClose(QTcpSocket* socket, const std::string& response) {
    socket->write(response.data(), static_cast<qint64>(response.size()));
    QObject::connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
    QTimer::singleShot(kCloseGraceMs, socket, [socket] {
        socket->abort();
        socket->deleteLater();
    });
    socket->disconnectFromHost();
}

void HttpExchange::readHead() {
    if (answered_) {
        socket_->readAll();
        return;
    }
    const QByteArray seen = socket_->peek(static_cast<qint64>(HttpRequestHead::kMaxBytes));
    const std::string bytes(seen.constData(), static_cast<std::size_t>(seen.size()));
    const std::optional<std::size_t> length = HttpRequestHead::headLength(bytes);
    if (!length) {
        if (bytes.size() >= HttpRequestHead::kMaxBytes)
            answer(
                WebFiles::error(431, "Request Header Fields Too Large", "request head over 8 KiB"));
        return;
    }
    const std::optional<HttpRequestHead> head = HttpRequestHead::parse(bytes.substr(0, *length));
    if (!head)
        return answer(WebFiles::error(400, "Bad Request", "not an HTTP/1.1 request"));
    if (head->isWebSocketUpgrade()) {
        if (!head->fromOwnPage())
            return answer(WebFiles::error(403, "Forbidden", "WebSocket from another site"));
        timeout_.stop();
        disconnect(socket_, nullptr, this, nullptr);
        QTcpSocket* socket = socket_;
        socket_ = nullptr;
        socket->setParent(nullptr);
        upgrade_(socket, std::move(ticket_));
        deleteLater();
        return;
    }
    socket_->read(static_cast<qint64>(*length));
    serve(*head);
}

void HttpExchange::serve(const HttpRequestHead& head) {
    if (head.method != "GET" && head.method != "HEAD")
        return answer(WebFiles::error(405, "Method Not Allowed", "GET only"));
    const std::optional<WebFiles::File> file = WebFiles::find(head.path);
    if (!file)
        return answer(WebFiles::error(404, "Not Found", "no such file"));
    answer(WebFiles::response(200, "OK", file->contentType, file->body, head.method == "GET"));
}

void HttpExchange::answer(const std::string& response) {
    if (answered_ || !socket_)
        return;
    answered_ = true;
    timeout_.stop();
    socket_->write(response.data(), static_cast<qint64>(response.size()));
    socket_->disconnectFromHost();
    QTimer::singleShot(kCloseGraceMs, this, [this] { deleteLater(); });
}

} // namespace wvc
