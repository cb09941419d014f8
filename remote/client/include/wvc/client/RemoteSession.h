#pragma once
/// @file RemoteSession.h
/// @brief A viewer's session with a wvc server, as both the handheld app and the scripted
/// client use it: the two channels (ViewerConnection), decoding off the UI thread
/// (FrameDecoder), a paced display queue (DisplayQueue), series playing with pause/rollback
/// (paper section 4), drags (section 5) and statistics.

#include "wvc/client/DecodedFrame.h"
#include "wvc/client/SessionStats.h"
#include "wvc/client/ViewerConnection.h"

#include <QElapsedTimer>
#include <QObject>

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace wvc {

class DisplayQueue;
class FrameDecoder;

/// @brief Drives one viewer session. All calls and signals on the creating thread.
/// play() asks for a series of frames and, when the series has been shown (or, pipelined,
/// when its first frame has arrived), for the next, until pause(), the end of the centerline or the
/// frame budget. pause() drops the frames not shown yet and tells the server which frame is on
/// screen, so the server rolls back to it.
class RemoteSession : public QObject {
    Q_OBJECT
public:
    explicit RemoteSession(QObject* parent = nullptr);
    ~RemoteSession() override;

    /// Connects; ready() or failed() follows.
    void start(const ViewerSettings& settings);

    /// Plays series until paused, at the end of the path, or after `maxFrames` play frames
    /// (-1: no limit).
    void play(int maxFrames = -1, int direction = 0);
    /// Stops playing; the frame on screen becomes the server's state.
    void pause();
    void step(int cameraIndex);
    void setDirection(int direction);
    void flip();
    void setMainView(ViewType view);
    /// Rotate (or zoom) drag through pen positions in full-frame pixels.
    void drag(bool zoom, const std::vector<protocol::PenPosition>& pen, bool penUp = true);
    void setFrameSize(protocol::FrameSizeMode mode);
    void setSeriesLength(int length);
    void setCodec(CodecId codec, int quality);
    void refresh();
    /// Flags the frame on screen as a view to review (Bookmark; the workstation lists it);
    /// false when no frame is on screen yet. commandFinished() brings the server's answer.
    bool bookmark(const QString& note = QString());
    /// Turns the camera to the reading's next missed region (one still; the command is
    /// rejected when none is left). Only where readingAvailable().
    void nextMissedRegion();
    /// Says goodbye and closes; closed() follows.
    void goodbye();

    bool isReady() const { return connection_->isReady(); }
    bool isPlaying() const { return playing_; }
    /// Nothing outstanding: no command waiting for its answer, no frame being decoded or
    /// waiting to be shown, not playing.
    bool isIdle() const;
    const SessionStats& stats() const { return stats_; }
    const protocol::Welcome& welcome() const { return connection_->welcome(); }
    /// The session state from the latest CommandDone.
    const protocol::CommandDone& lastDone() const { return lastDone_; }
    /// The server keeps a reading for its study and sends its status (known once ready()).
    bool readingAvailable() const { return connection_->readingOffered(); }
    /// The latest reading status from the server (none before the first frame, or from a
    /// server without the reading extension).
    std::optional<protocol::ReadingStatus> readingStatus() const { return reading_; }
    /// The frame on screen (null before the first).
    DecodedFramePtr currentFrame() const;
    /// Seconds from the first play request to the last play frame shown.
    double playElapsedS() const { return playStartS_ < 0 ? 0.0 : lastPlayShownS_ - playStartS_; }
    std::size_t playFramesShown() const { return playFramesShown_; }

signals:
    void ready();
    void frameShown(wvc::DecodedFramePtr frame);
    /// Every frame as it arrives, payloads included, before decoding (direct connections).
    void frameArrived(const wvc::protocol::Frame& frame);
    void commandFinished(const wvc::protocol::CommandDone& done);
    /// The server's reading status changed (coverage of the colon wall).
    void readingChanged(const wvc::protocol::ReadingStatus& status);
    /// A non-fatal ErrorReport from the server.
    void serverError(const QString& message);
    void playStopped();
    /// Emitted when the session becomes idle (see isIdle()).
    void idle();
    void failed(wvc::ViewerErrorKind kind, const QString& message);
    void closed();

private:
    std::uint32_t sendCommand(protocol::Command command);
    void requestSeries();
    void onFrameReceived(std::shared_ptr<protocol::Frame> frame);
    void onDecoded(DecodedFramePtr frame);
    void onFrameShown(DecodedFramePtr frame);
    void onCommandDone(const protocol::CommandDone& done);
    void maybeContinuePlaying();
    void checkIdle();
    void failWith(ViewerErrorKind kind, const QString& message);

    /// @brief A play command in flight.
    struct PlayRequest {
        int requested = 0;
        int shown = 0;
        int received = 0;
        bool done = false;
        int sent = 0; ///< from its CommandDone
        double sentAtS = 0;
        bool waitRecorded = false;
    };

    ViewerSettings settings_;
    ViewerConnection* connection_;
    DisplayQueue* display_;
    std::unique_ptr<FrameDecoder> decoder_;
    SessionStats stats_;
    QElapsedTimer clock_;
    bool clockStarted_ = false;
    double playStartS_ = -1, lastPlayShownS_ = 0;
    std::size_t playFramesShown_ = 0;
    protocol::CommandDone lastDone_;
    std::map<std::uint32_t, PlayRequest> plays_; ///< by command seq
    bool playing_ = false;
    int playBudget_ = -1;             ///< frames still allowed in this play (-1: unlimited)
    int playRequested_ = 0;           ///< frames asked for in this play, less those never sent
    std::uint32_t dropBeforeSeq_ = 0; ///< frames of commands before this one are stale
    int decodesInFlight_ = 0;
    bool wasIdle_ = true;
    bool failed_ = false;
    int seriesLength_ = protocol::kDefaultSeriesLength;
    std::optional<protocol::ReadingStatus> reading_;
};

} // namespace wvc
