#pragma once
/// @file HttpExchange.h
/// @brief Private: one connection to the web viewer's port until its request head is in:
/// answered with a file of the page (or an error) and closed, or handed on as a WebSocket
/// upgrade. Bounded: the head within kMaxBytes and the handshake timeout.

#include "HttpRequestHead.h"

#include "wvc/server/ConnectionAdmission.h"

#include <QObject>
#include <QTimer>

#include <functional>
#include <string>

class QTcpSocket;

namespace wvc {

/// @brief Reads one request head (peeking, so an upgrade's bytes stay in the socket).
class HttpExchange : public QObject {
public:
    /// Called with the socket (parent cleared) and the ticket for a WebSocket upgrade.
    using Upgrade = std::function<void(QTcpSocket*, ConnectionAdmission::Ticket)>;

    /// Takes `socket` as its child; answers 408 after `timeoutMs` without a whole head.
    HttpExchange(QTcpSocket* socket, ConnectionAdmission::Ticket ticket, int timeoutMs,
                 Upgrade upgrade, QObject* parent);

    /// Writes `response`, closes and deletes `socket` (a refusal before any exchange).
    static void answerAndClose(QTcpSocket* socket, const std::string& response);

private:
    void readHead();
    void serve(const HttpRequestHead& head);
    void answer(const std::string& response);
    QTcpSocket* socket_;
    ConnectionAdmission::Ticket ticket_;
    Upgrade upgrade_;
    QTimer timeout_;
    bool answered_ = false;
};

} // namespace wvc
