/// @file ViewerConnection.cxx
#include "wvc/client/ViewerConnection.h"

#include "TlsPin.h"
#include "wvc/core/Error.h"
#include "wvc/protocol/MessageEncoder.h"

#include <QHostAddress>
#include <QSslSocket>
#include <QTcpSocket>

namespace wvc {

using namespace protocol;

ViewerConnection::ViewerConnection(QObject* parent) : QObject(parent) {
    handshakeTimer_.setSingleShot(true);
    replyTimer_.setSingleShot(true);
    connect(&handshakeTimer_, &QTimer::timeout, this, [this] {
        fail(ViewerErrorKind::Timeout, "no answer from " + serverName() + " within " +
                                           QString::number(settings_.connectTimeoutMs) +
                                           " ms while connecting");
    });
    connect(&replyTimer_, &QTimer::timeout, this, [this] {
        fail(ViewerErrorKind::Timeout, serverName() + " stopped answering (nothing for " +
                                           QString::number(settings_.replyTimeoutMs) + " ms)");
    });
    connect(&keepAliveTimer_, &QTimer::timeout, this, [this] {
        sendOn(rendering_, KeepAlive{});
        sendOn(command_, KeepAlive{});
    });
}

ViewerConnection::~ViewerConnection() {
    shutDown();
}

QString ViewerConnection::serverName() const {
    return QString::fromStdString(settings_.host) + ":" + QString::number(settings_.port);
}

void ViewerConnection::open(const ViewerSettings& settings) {
    settings_ = settings;
    if (state_ != State::Idle)
        return fail(ViewerErrorKind::Protocol, "connection opened twice");
    offerReading_ = settings_.reading;
    state_ = State::Rendering;
    handshakeTimer_.start(settings_.connectTimeoutMs);
    rendering_ = makeSocket();
    if (rendering_)
        connectSocket(rendering_);
}

QTcpSocket* ViewerConnection::makeSocket() {
    QTcpSocket* socket = nullptr;
    if (settings_.tls.enabled) {
        if (!QSslSocket::supportsSsl()) {
            fail(ViewerErrorKind::Tls, "TLS asked for but Qt has no TLS support here");
            return nullptr;
        }
        auto* ssl = new QSslSocket(this);
        try {
            client::configureTls(*ssl, settings_.tls);
        } catch (const Error& e) {
            delete ssl;
            fail(ViewerErrorKind::Tls, QString::fromStdString(e.what()));
            return nullptr;
        }
        socket = ssl;
    } else {
        socket = new QTcpSocket(this);
    }
    socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);
    if (!settings_.localAddress.empty() &&
        !socket->bind(QHostAddress(QString::fromStdString(settings_.localAddress)), 0)) {
        const QString why = socket->errorString();
        delete socket;
        fail(ViewerErrorKind::ServerGone,
             "cannot connect from " + QString::fromStdString(settings_.localAddress) + ": " + why);
        return nullptr;
    }
    return socket;
}

void ViewerConnection::connectSocket(QTcpSocket* socket) {
    auto& parser = socket == rendering_ ? renderingParser_ : commandParser_;
    connect(socket, &QTcpSocket::readyRead, this,
            [this, socket, &parser] { onReadable(socket, parser); });
    connect(socket, &QTcpSocket::disconnected, this, [this, socket] { onSocketClosed(socket); });
    connect(socket, &QAbstractSocket::errorOccurred, this, [this, socket] {
        if (state_ == State::Closed)
            return;
        if (socket->error() == QAbstractSocket::RemoteHostClosedError)
            return onSocketClosed(socket);
        fail(ViewerErrorKind::ServerGone,
             "cannot talk to " + serverName() + ": " + socket->errorString());
    });
    const QString host = QString::fromStdString(settings_.host);
    auto* ssl = qobject_cast<QSslSocket*>(socket);
    if (!ssl) {
        connect(socket, &QTcpSocket::connected, this, [this, socket] { onConnected(socket); });
        socket->connectToHost(host, settings_.port);
        return;
    }
    const QString pin = client::normalizedFingerprint(settings_.tls.pinnedSha256);
    if (!settings_.tls.pinnedSha256.empty() && pin.isEmpty())
        return fail(ViewerErrorKind::Tls, "the pinned fingerprint is not 64 hex digits");
    connect(ssl, QOverload<const QList<QSslError>&>::of(&QSslSocket::sslErrors), this,
            [this, ssl, pin](const QList<QSslError>& errors) {
                if (!pin.isEmpty()) {
                    const QString actual = client::certificateFingerprint(ssl->peerCertificate());
                    if (actual == pin)
                        return ssl->ignoreSslErrors();
                    return fail(ViewerErrorKind::Tls, "certificate of " + serverName() +
                                                          " does not match the pinned SHA-256 "
                                                          "(its SHA-256 is " +
                                                          actual + ")");
                }
                QStringList text;
                for (const auto& e : errors)
                    text << e.errorString();
                fail(ViewerErrorKind::Tls,
                     "certificate of " + serverName() + " not trusted: " + text.join("; "));
            });
    connect(ssl, &QSslSocket::encrypted, this, [this, ssl, pin] {
        if (!pin.isEmpty() && client::certificateFingerprint(ssl->peerCertificate()) != pin)
            return fail(ViewerErrorKind::Tls,
                        "certificate of " + serverName() + " does not match the pinned SHA-256");
        onConnected(ssl);
    });
    ssl->connectToHostEncrypted(host, settings_.port);
}

void ViewerConnection::onConnected(QTcpSocket* socket) {
    if (socket == rendering_) {
        Hello hello;
        hello.token = settings_.token;
        hello.sizeMode = settings_.sizeMode;
        hello.codec = static_cast<std::uint8_t>(settings_.codec);
        hello.quality = static_cast<std::uint8_t>(std::clamp(settings_.quality, 1, 100));
        hello.mainView = settings_.mainView;
        hello.seriesLength = static_cast<std::uint16_t>(
            std::clamp<int>(settings_.seriesLength, 1, kMaxSeriesLength));
        hello.clientName = settings_.clientName.substr(0, kMaxTextBytes);
        hello.features = offerReading_ ? kFeatureReading : 0;
        sendOn(socket, hello);
    } else {
        sendOn(socket, CommandHello{welcome_.clientId, welcome_.secret});
    }
}

void ViewerConnection::onReadable(QTcpSocket* socket, MessageParser& parser) {
    while (state_ != State::Closed && socket->bytesAvailable() > 0) {
        const QByteArray bytes = socket->read(256 * 1024);
        ParseResult result =
            parser.feed(reinterpret_cast<const std::uint8_t*>(bytes.constData()), bytes.size());
        for (Message& m : result.messages) {
            if (state_ == State::Closed)
                return;
            onMessage(socket, std::move(m));
        }
        if (result.error && state_ != State::Closed)
            return fail(ViewerErrorKind::Protocol,
                        QString("bad message from the server: ") +
                            parseErrorName(result.error->code) + " (" +
                            QString::fromStdString(result.error->detail) + ")");
    }
}

void ViewerConnection::onMessage(QTcpSocket* socket, Message&& message) {
    if (outstanding_ > 0)
        replyTimer_.start(settings_.replyTimeoutMs);
    if (auto* refusal = std::get_if<Refusal>(&message))
        return onRefusal(*refusal);
    if (std::holds_alternative<KeepAlive>(message))
        return;
    const bool onRendering = socket == rendering_;
    if (auto* w = std::get_if<Welcome>(&message); w && onRendering && state_ == State::Rendering) {
        welcome_ = *w;
        state_ = State::Command;
        command_ = makeSocket();
        if (command_)
            connectSocket(command_);
        return;
    }
    if (std::holds_alternative<CommandWelcome>(message) && !onRendering &&
        state_ == State::Command) {
        state_ = State::Ready;
        handshakeTimer_.stop();
        keepAliveTimer_.start(settings_.keepAliveMs);
        emit ready();
        return;
    }
    if (state_ != State::Ready || !onRendering)
        return fail(ViewerErrorKind::Protocol,
                    QString("unexpected %1 message from the server")
                        .arg(messageTypeName(static_cast<std::uint16_t>(messageTypeOf(message)))));
    if (auto* frame = std::get_if<Frame>(&message))
        emit frameReceived(std::make_shared<Frame>(std::move(*frame)));
    else if (auto* done = std::get_if<CommandDone>(&message)) {
        outstanding_ = std::max(0, outstanding_ - 1);
        if (outstanding_ == 0)
            replyTimer_.stop();
        emit commandDone(*done);
    } else if (auto* report = std::get_if<ErrorReport>(&message)) {
        emit errorReport(*report);
    } else if (auto* status = std::get_if<ReadingStatus>(&message)) {
        if (!offerReading_)
            return fail(ViewerErrorKind::Protocol,
                        "reading status from the server, never asked for");
        emit readingStatus(*status);
    }
}

void ViewerConnection::retryWithoutFeatures() {
    for (QTcpSocket* s : {rendering_, command_})
        if (s) {
            s->disconnect(this);
            s->abort();
            s->deleteLater();
        }
    rendering_ = command_ = nullptr;
    renderingParser_ = MessageParser(Sender::Server);
    commandParser_ = MessageParser(Sender::Server);
    offerReading_ = false;
    rendering_ = makeSocket();
    if (rendering_)
        connectSocket(rendering_);
}

void ViewerConnection::onRefusal(const Refusal& refusal) {
    const QString text = QString::fromStdString(refusal.text);
    const QString why = QString("%1 refused the connection: %2%3")
                            .arg(serverName(), refusalReasonName(refusal.reason),
                                 text.isEmpty() ? QString() : " (" + text + ")");
    if (state_ == State::Rendering && offerReading_ &&
        (refusal.reason == RefusalReason::BadHello ||
         refusal.reason == RefusalReason::ProtocolViolation))
        return retryWithoutFeatures(); // a server from before the reading extension
    if (refusal.reason == RefusalReason::VersionMismatch)
        return fail(ViewerErrorKind::VersionMismatch, why);
    if (refusal.reason == RefusalReason::ShuttingDown) // its goodbye: worth another try later
        return fail(ViewerErrorKind::ServerGone, serverName() + " is shutting down");
    fail(ViewerErrorKind::Refused, why);
}

void ViewerConnection::onSocketClosed(QTcpSocket* socket) {
    if (state_ == State::Closed)
        return;
    fail(ViewerErrorKind::ServerGone, serverName() + " closed the " +
                                          (socket == rendering_ ? "rendering" : "command") +
                                          " channel");
}

void ViewerConnection::sendOn(QTcpSocket* socket, const Message& message) {
    if (!socket || state_ == State::Closed)
        return;
    const std::vector<std::uint8_t> bytes = MessageEncoder::encode(message);
    socket->write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
}

std::uint32_t ViewerConnection::send(Command command) {
    if (state_ != State::Ready)
        return 0;
    command.seq = nextSeq_++;
    try {
        sendOn(command_, command);
    } catch (const Error& e) {
        fail(ViewerErrorKind::Protocol, QString("cannot send command: ") + e.what());
        return 0;
    }
    if (command.kind != CommandKind::Goodbye) {
        ++outstanding_;
        replyTimer_.start(settings_.replyTimeoutMs);
    }
    return command.seq;
}

void ViewerConnection::close() {
    if (state_ == State::Closed)
        return;
    if (state_ == State::Ready) {
        Command bye;
        bye.kind = CommandKind::Goodbye;
        send(bye);
        command_->flush();
        rendering_->flush();
    }
    shutDown();
    emit closed();
}

void ViewerConnection::fail(ViewerErrorKind kind, const QString& message) {
    if (state_ == State::Closed)
        return;
    shutDown();
    emit failed(kind, message);
}

void ViewerConnection::shutDown() {
    state_ = State::Closed;
    handshakeTimer_.stop();
    replyTimer_.stop();
    keepAliveTimer_.stop();
    for (QTcpSocket* s : {rendering_, command_}) {
        if (!s)
            continue;
        s->disconnect(this);
        if (s->state() == QAbstractSocket::ConnectedState)
            s->disconnectFromHost(); // flushes pending output (e.g. Goodbye) first
        else
            s->abort();
        s->deleteLater();
    }
    rendering_ = command_ = nullptr;
}

} // namespace wvc
