#pragma once
/// @file ViewerConnection.h
/// @brief The client end of the two channels (docs/PROTOCOL.md): opens the rendering channel
/// and sends Hello, gets the client id, opens the command channel with it, then sends
/// commands and delivers the server's messages. Lives on the thread that creates it (Qt
/// sockets, no blocking calls).

#include "wvc/client/ViewerError.h"
#include "wvc/client/ViewerSettings.h"
#include "wvc/protocol/MessageParser.h"
#include "wvc/protocol/Messages.h"

#include <QObject>
#include <QTimer>

#include <memory>

class QTcpSocket;

namespace wvc {

/// @brief Two protocol channels to one server. Emits ready() once both are up, then
/// frameReceived/commandDone/errorReport in the order the server sent them; failed() once
/// (and never anything after it) when the server refuses us, goes away, breaks the protocol,
/// or does not answer in time.
class ViewerConnection : public QObject {
    Q_OBJECT
public:
    explicit ViewerConnection(QObject* parent = nullptr);
    ~ViewerConnection() override;

    /// Starts connecting; ready() or failed() follows.
    void open(const ViewerSettings& settings);
    /// Sends a command on the command channel with the next sequence number (its `seq` is
    /// overwritten) and returns that number; 0 when not connected.
    std::uint32_t send(protocol::Command command);
    /// Sends Goodbye and closes both channels; emits closed() (not failed()).
    void close();

    bool isReady() const { return state_ == State::Ready; }
    const protocol::Welcome& welcome() const { return welcome_; }
    /// Commands sent whose CommandDone has not arrived yet.
    int outstandingCommands() const { return outstanding_; }
    /// The server sends reading status and takes NextMissed (its Hello offered
    /// kFeatureReading and was accepted). Known once ready() has come.
    bool readingOffered() const { return offerReading_; }

signals:
    void ready();
    void frameReceived(std::shared_ptr<wvc::protocol::Frame> frame);
    void commandDone(const wvc::protocol::CommandDone& done);
    void errorReport(const wvc::protocol::ErrorReport& report);
    void readingStatus(const wvc::protocol::ReadingStatus& status);
    void failed(wvc::ViewerErrorKind kind, const QString& message);
    void closed();

private:
    enum class State { Idle, Rendering, Command, Ready, Closed };
    QTcpSocket* makeSocket();
    void connectSocket(QTcpSocket* socket);
    void onConnected(QTcpSocket* socket);
    void onReadable(QTcpSocket* socket, protocol::MessageParser& parser);
    void onMessage(QTcpSocket* socket, protocol::Message&& message);
    void onRefusal(const protocol::Refusal& refusal);
    void onSocketClosed(QTcpSocket* socket);
    void sendOn(QTcpSocket* socket, const protocol::Message& message);
    void fail(ViewerErrorKind kind, const QString& message);
    void shutDown();
    /// An older server refused the Hello with the features byte: connect again without it.
    void retryWithoutFeatures();
    QString serverName() const;

    ViewerSettings settings_;
    State state_ = State::Idle;
    QTcpSocket* rendering_ = nullptr;
    QTcpSocket* command_ = nullptr;
    protocol::MessageParser renderingParser_{protocol::Sender::Server};
    protocol::MessageParser commandParser_{protocol::Sender::Server};
    protocol::Welcome welcome_;
    QTimer handshakeTimer_;
    QTimer replyTimer_;
    QTimer keepAliveTimer_;
    std::uint32_t nextSeq_ = 1;
    int outstanding_ = 0;
    bool offerReading_ = false;
};

} // namespace wvc
