/// @file RemoteSession.cxx
#include "wvc/client/RemoteSession.h"

#include "wvc/client/DisplayQueue.h"
#include "wvc/client/FrameDecoder.h"
#include "wvc/protocol/Wire.h"

namespace wvc {

using namespace protocol;

RemoteSession::RemoteSession(QObject* parent)
    : QObject(parent), connection_(new ViewerConnection(this)), display_(new DisplayQueue(this)),
      decoder_(std::make_unique<FrameDecoder>(this)) {
    connect(connection_, &ViewerConnection::ready, this, [this] {
        clock_.start();
        clockStarted_ = true;
        emit ready();
    });
    connect(connection_, &ViewerConnection::frameReceived, this, &RemoteSession::onFrameReceived);
    connect(connection_, &ViewerConnection::commandDone, this, &RemoteSession::onCommandDone);
    connect(connection_, &ViewerConnection::errorReport, this, [this](const ErrorReport& r) {
        emit serverError(QString("server error %1 for command %2: %3")
                             .arg(static_cast<int>(r.code))
                             .arg(r.seq)
                             .arg(QString::fromStdString(r.text)));
    });
    connect(connection_, &ViewerConnection::readingStatus, this, [this](const ReadingStatus& s) {
        reading_ = s;
        emit readingChanged(s);
    });
    connect(connection_, &ViewerConnection::failed, this, &RemoteSession::failWith);
    connect(connection_, &ViewerConnection::closed, this, &RemoteSession::closed);
    connect(display_, &DisplayQueue::frameShown, this, &RemoteSession::onFrameShown);
}

RemoteSession::~RemoteSession() = default;

void RemoteSession::start(const ViewerSettings& settings) {
    settings_ = settings;
    seriesLength_ = std::clamp<int>(settings.seriesLength, 1, kMaxSeriesLength);
    display_->setIntervalMs(settings.displayIntervalMs);
    decoder_->setDeviceFrameMs(settings.deviceFrameMs);
    connection_->open(settings);
}

bool RemoteSession::isIdle() const {
    return connection_->outstandingCommands() == 0 && decodesInFlight_ == 0 &&
           display_->pending() == 0 && !playing_;
}

DecodedFramePtr RemoteSession::currentFrame() const {
    return display_->current();
}

std::uint32_t RemoteSession::sendCommand(Command command) {
    if (failed_)
        return 0;
    const std::uint32_t seq = connection_->send(std::move(command));
    wasIdle_ = false;
    return seq;
}

void RemoteSession::play(int maxFrames, int direction) {
    if (!isReady() || playing_)
        return;
    playing_ = true;
    playBudget_ = maxFrames;
    playRequested_ = 0;
    if (direction != 0)
        setDirection(direction);
    requestSeries();
}

void RemoteSession::requestSeries() {
    int n = seriesLength_;
    if (playBudget_ >= 0)
        n = std::min(n, playBudget_ - playRequested_);
    if (n <= 0 || lastDone_.atEnd) {
        playing_ = false;
        emit playStopped();
        return checkIdle();
    }
    Command c;
    c.kind = CommandKind::Play;
    c.seriesLength = static_cast<std::uint16_t>(n);
    const double now = clock_.isValid() ? clock_.nsecsElapsed() / 1e9 : 0.0;
    if (playStartS_ < 0)
        playStartS_ = now;
    const std::uint32_t seq = sendCommand(c);
    if (!seq)
        return;
    playRequested_ += n;
    PlayRequest request;
    request.requested = n;
    request.sentAtS = now;
    plays_[seq] = request;
}

void RemoteSession::pause() {
    const bool wasPlaying = playing_;
    playing_ = false;
    const int dropped = display_->dropPending();
    stats_.framesDropped += static_cast<std::size_t>(dropped);
    const DecodedFramePtr onScreen = display_->current();
    if (!onScreen) {
        if (wasPlaying)
            emit playStopped();
        return checkIdle();
    }
    Command c;
    c.kind = CommandKind::Pause;
    c.frameIndex = onScreen->info.frameIndex;
    const std::uint32_t seq = sendCommand(c);
    if (seq)
        dropBeforeSeq_ = seq; // frames of earlier commands still on their way are stale
    plays_.clear();
    if (wasPlaying)
        emit playStopped();
}

bool RemoteSession::bookmark(const QString& note) {
    const DecodedFramePtr onScreen = display_->current();
    if (!onScreen)
        return false;
    Command c;
    c.kind = CommandKind::Bookmark;
    c.frameIndex = onScreen->info.frameIndex;
    c.note = note.left(200).toStdString();
    return sendCommand(c) != 0;
}

void RemoteSession::step(int cameraIndex) {
    Command c;
    c.kind = CommandKind::Step;
    c.cameraIndex = cameraIndex;
    sendCommand(c);
}

void RemoteSession::nextMissedRegion() {
    if (!readingAvailable())
        return;
    Command c;
    c.kind = CommandKind::NextMissed;
    sendCommand(c);
}

void RemoteSession::setDirection(int direction) {
    Command c;
    c.kind = CommandKind::Direction;
    c.direction = static_cast<std::int8_t>(direction < 0 ? -1 : 1);
    sendCommand(c);
    lastDone_.atEnd = false; // the other way may have room
}

void RemoteSession::flip() {
    Command c;
    c.kind = CommandKind::Flip;
    sendCommand(c);
}

void RemoteSession::setMainView(ViewType view) {
    Command c;
    c.kind = CommandKind::MainView;
    c.mainView = view;
    sendCommand(c);
}

void RemoteSession::drag(bool zoom, const std::vector<PenPosition>& pen, bool penUp) {
    Command c;
    c.kind = zoom ? CommandKind::ZoomDrag : CommandKind::RotateDrag;
    c.pen = pen;
    c.penUp = penUp;
    sendCommand(c);
}

void RemoteSession::setFrameSize(FrameSizeMode mode) {
    Command c;
    c.kind = CommandKind::FrameSize;
    c.sizeMode = mode;
    sendCommand(c);
}

void RemoteSession::setSeriesLength(int length) {
    seriesLength_ = std::clamp<int>(length, 1, kMaxSeriesLength);
    Command c;
    c.kind = CommandKind::SeriesLength;
    c.seriesLength = static_cast<std::uint16_t>(seriesLength_);
    sendCommand(c);
}

void RemoteSession::setCodec(CodecId codec, int quality) {
    Command c;
    c.kind = CommandKind::Codec;
    c.codec = static_cast<std::uint8_t>(codec);
    c.quality = static_cast<std::uint8_t>(std::clamp(quality, 1, 100));
    sendCommand(c);
}

void RemoteSession::refresh() {
    Command c;
    c.kind = CommandKind::Refresh;
    sendCommand(c);
}

void RemoteSession::goodbye() {
    playing_ = false;
    connection_->close();
}

void RemoteSession::onFrameReceived(std::shared_ptr<Frame> frame) {
    ++stats_.framesReceived;
    stats_.bytesImage += frame->image.size();
    stats_.bytesVector += frame->vector.size();
    emit frameArrived(*frame);
    if (frame->commandSeq < dropBeforeSeq_) {
        ++stats_.framesDropped;
        return;
    }
    auto play = plays_.find(frame->commandSeq);
    if (play != plays_.end() && play->second.received++ == 0)
        maybeContinuePlaying(); // pipelined: the next series may queue behind this one now
    ++decodesInFlight_;
    decoder_->submit(std::move(frame), [this](DecodedFramePtr d) { onDecoded(std::move(d)); });
}

void RemoteSession::onDecoded(DecodedFramePtr frame) {
    --decodesInFlight_;
    if (failed_)
        return;
    if (!frame->error.empty())
        return failWith(ViewerErrorKind::Protocol,
                        QString("undecodable frame %1 from the server: %2")
                            .arg(frame->info.frameIndex)
                            .arg(QString::fromStdString(frame->error)));
    if (frame->info.commandSeq < dropBeforeSeq_) {
        ++stats_.framesDropped;
        return checkIdle();
    }
    display_->push(std::move(frame));
}

void RemoteSession::onFrameShown(DecodedFramePtr frame) {
    const double now = clock_.nsecsElapsed() / 1e9;
    const Frame& info = frame->info;
    ++stats_.framesShown;
    stats_.shownIndices.push_back(info.frameIndex);
    stats_.shownCameras.push_back(info.cameraIndex);
    stats_.elapsedS = now;
    stats_.decodeMsTotal += frame->decodeMs;
    stats_.serverRenderMsTotal += info.renderMs;
    stats_.serverComposeMsTotal += info.composeMs;
    stats_.serverEncodeMsTotal += info.encodeMs;
    (info.size == FrameSize::Full ? stats_.fullFrames : stats_.halfFrames)++;
    ++stats_.codecFrames[protocol::codecWireName(info.codec)];
    auto play = plays_.find(info.commandSeq);
    if (play != plays_.end()) {
        ++play->second.shown;
        ++playFramesShown_;
        lastPlayShownS_ = now;
        if (!play->second.waitRecorded) {
            play->second.waitRecorded = true;
            stats_.seriesWaitS.push_back(now - play->second.sentAtS);
        }
    }
    emit frameShown(frame);
    maybeContinuePlaying();
    checkIdle();
}

void RemoteSession::onCommandDone(const CommandDone& done) {
    lastDone_ = done;
    auto play = plays_.find(done.seq);
    if (play != plays_.end()) {
        play->second.done = true;
        play->second.sent = static_cast<int>(done.framesSent);
        playRequested_ -= play->second.requested - play->second.sent; // frames never sent
        if (done.status != CommandStatus::Ok)
            playing_ = false;
    }
    emit commandFinished(done);
    maybeContinuePlaying();
    checkIdle();
}

void RemoteSession::maybeContinuePlaying() {
    // Forget finished series; see whether the newest one allows asking for the next.
    for (auto it = plays_.begin(); it != plays_.end();)
        it = (it->second.done && it->second.shown >= it->second.sent) ? plays_.erase(it)
                                                                      : std::next(it);
    if (!playing_)
        return;
    // Pipelined: one series queued behind the one being rendered, so the server never waits
    // for a request; the paper's client asks only once everything has been shown.
    const bool pipelinedReady =
        settings_.pipelined && plays_.size() == 1 &&
        (plays_.begin()->second.done || plays_.begin()->second.received > 0);
    if (plays_.empty() || pipelinedReady)
        requestSeries();
}

void RemoteSession::checkIdle() {
    const bool now = isIdle();
    if (now && !wasIdle_) {
        wasIdle_ = true;
        emit idle();
    } else if (!now) {
        wasIdle_ = false;
    }
}

void RemoteSession::failWith(ViewerErrorKind kind, const QString& message) {
    if (failed_)
        return;
    failed_ = true;
    playing_ = false;
    display_->dropPending();
    emit failed(kind, message);
}

} // namespace wvc
