#include "wvc/client/ReconnectingSession.h"

namespace wvc {

bool isTransientViewerError(ViewerErrorKind kind) {
    return kind == ViewerErrorKind::ServerGone || kind == ViewerErrorKind::Timeout;
}

ReconnectingSession::ReconnectingSession(QObject* parent, ReconnectBackoff::Policy policy)
    : QObject(parent), backoff_(policy) {
    retryTimer_.setSingleShot(true);
    connect(&retryTimer_, &QTimer::timeout, this, &ReconnectingSession::startSession);
}

ReconnectingSession::~ReconnectingSession() = default;

void ReconnectingSession::connectTo(const ViewerSettings& settings) {
    settings_ = settings;
    stopped_ = false;
    resuming_ = false;
    resume_.clear();
    backoff_.reset();
    retryTimer_.stop();
    startSession();
}

void ReconnectingSession::startSession() {
    if (stopped_)
        return;
    if (session_) {
        session_->disconnect(this);
        session_->deleteLater();
    }
    session_ = new RemoteSession(this);
    connect(session_, &RemoteSession::ready, this, &ReconnectingSession::onReady);
    connect(session_, &RemoteSession::failed, this, &ReconnectingSession::onFailed);
    connect(session_, &RemoteSession::frameShown, this,
            [this](const DecodedFramePtr& frame) { resume_.record(*frame); });
    connect(session_, &RemoteSession::commandFinished, this,
            [this](const protocol::CommandDone& done) { resume_.record(done); });
    emit sessionStarted(session_);
    session_->start(resume_.helloSettings(settings_));
}

void ReconnectingSession::onReady() {
    backoff_.reset();
    const bool resumed = resuming_ && !resume_.empty();
    if (resuming_)
        ++reconnects_;
    resuming_ = false;
    resume_.apply(*session_); // a refresh on a first connection
    emit ready(resumed);
}

void ReconnectingSession::onFailed(ViewerErrorKind kind, const QString& message) {
    if (stopped_)
        return;
    if (!isTransientViewerError(kind)) {
        emit failed(kind, message);
        return;
    }
    resuming_ = true;
    const int delay = backoff_.nextDelayMs();
    emit reconnecting(backoff_.attempts(), delay, message);
    retryTimer_.start(delay);
}

void ReconnectingSession::stop() {
    stopped_ = true;
    retryTimer_.stop();
    if (session_ && session_->isReady())
        session_->goodbye();
}

} // namespace wvc
