#pragma once
/// @file ReconnectingSession.h
/// @brief A viewer session that survives losing its server: after a drop, a timeout or a
/// server that shuts down it connects again with backoff (to the same address, which may be
/// a load balancer in front of several servers) and resumes where the viewer was.

#include "wvc/client/ReconnectBackoff.h"
#include "wvc/client/RemoteSession.h"
#include "wvc/client/SessionResume.h"

#include <QObject>
#include <QTimer>

namespace wvc {

/// @brief Owns the current RemoteSession and replaces it after a transient failure. All
/// calls and signals on the creating thread. A refusal (wrong token, server full, another
/// protocol version) or a TLS failure ends it for good: failed() follows.
class ReconnectingSession : public QObject {
    Q_OBJECT
public:
    explicit ReconnectingSession(QObject* parent = nullptr,
                                 ReconnectBackoff::Policy policy = ReconnectBackoff::Policy{});
    ~ReconnectingSession() override;

    /// Connects (a first connection: refresh; nothing to resume). Replaces any session.
    void connectTo(const ViewerSettings& settings);
    /// The current session (null before connectTo); it changes on every reconnect.
    RemoteSession* session() const { return session_; }
    bool isReady() const { return session_ && session_->isReady(); }
    /// Reconnects done so far (successful ones).
    int reconnects() const { return reconnects_; }
    /// Tries of the reconnect in progress (0 when connected).
    int attempts() const { return backoff_.attempts(); }
    const SessionResume& resume() const { return resume_; }
    /// Stops reconnecting; says goodbye when connected.
    void stop();

signals:
    /// A new RemoteSession was made (wire its signals): at connectTo and at each try.
    void sessionStarted(wvc::RemoteSession* session);
    /// Both channels are up; `resumed`: after a reconnect, the recorded state was restored.
    void ready(bool resumed);
    /// The connection is lost; the next try comes in `delayMs`.
    void reconnecting(int attempt, int delayMs, const QString& why);
    /// The server refused us, or TLS failed: no more tries.
    void failed(wvc::ViewerErrorKind kind, const QString& message);

private:
    void startSession();
    void onReady();
    void onFailed(ViewerErrorKind kind, const QString& message);

    ViewerSettings settings_;
    RemoteSession* session_ = nullptr;
    ReconnectBackoff backoff_;
    SessionResume resume_;
    QTimer retryTimer_;
    bool resuming_ = false;
    bool stopped_ = false;
    int reconnects_ = 0;
};

/// True for the failures worth another try: the server went away or stopped answering.
bool isTransientViewerError(ViewerErrorKind kind);

} // namespace wvc
