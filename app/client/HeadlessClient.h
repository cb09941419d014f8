#pragma once
/// @file HeadlessClient.h
/// @brief The scripted client: runs HeadlessOptions' steps on a RemoteSession and ends the
/// event loop with an exit code.

#include "FrameSaver.h"
#include "HeadlessOptions.h"

#include "wvc/client/RemoteSession.h"

#include <QObject>

#include <memory>
#include <string>

namespace wvc {

/// @brief Steps: connect, refresh, drag, play (with one pause), goodbye, write the stats.
/// Calls QCoreApplication::exit with 0, or prints one line and exits non-zero on failure.
class HeadlessClient : public QObject {
    Q_OBJECT
public:
    explicit HeadlessClient(HeadlessOptions options, QObject* parent = nullptr);
    void start();

private:
    enum class Step { Connecting, Refresh, Drag, Play, Resume, Done };
    void onIdle();
    void onFrameShown(const DecodedFramePtr& frame);
    void savePayload(const protocol::Frame& frame);
    void advance();
    void finish();
    void failAndExit(int code, const std::string& message);

    HeadlessOptions options_;
    RemoteSession session_;
    std::unique_ptr<FrameSaver> saver_;      ///< --save-frames
    std::unique_ptr<FrameSaver> plainSaver_; ///< --save-plain-frames
    Step step_ = Step::Connecting;
    bool paused_ = false;
    bool exiting_ = false;
    int serverErrors_ = 0;         ///< ErrorReports the server sent
    std::string firstServerError_; ///< the first of them, for the exit line
};

} // namespace wvc
