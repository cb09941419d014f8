#pragma once
/// @file PaperBenchHarness.h
/// @brief The real path of `wvc-bench paper`: an in-process StreamServer on its own thread,
/// a RenderWorker owning a CachedFrameSource, the link relay in front of the server, and
/// in-process RemoteSession clients (the headless client's library) driven on this thread.

#include "PaperBenchCache.h"
#include "PaperBenchLink.h"

#include "wvc/client/SessionStats.h"
#include "wvc/client/ViewerSettings.h"
#include "wvc/protocol/Messages.h"
#include "wvc/server/RenderWorker.h"

#include <functional>
#include <future>
#include <memory>
#include <vector>

class QThread;
class QObject;

namespace wvc {
class StreamServer;
}

namespace wvc::bench {

/// @brief What one scripted client run measured.
struct ClientRun {
    SessionStats stats;
    std::size_t framesShown = 0; ///< play or drag frames shown
    double elapsedS = 0;         ///< first request to last frame shown
    double fps() const { return elapsedS > 0 ? framesShown / elapsedS : 0.0; }
    double bytesPerSecond() const {
        return elapsedS > 0 ? double(stats.bytesImage + stats.bytesVector) / elapsedS : 0.0;
    }
    double bytesPerFrame() const {
        return stats.framesReceived
                   ? double(stats.bytesImage + stats.bytesVector) / stats.framesReceived
                   : 0.0;
    }
};

/// @brief Server, render worker and link relay for one benchmark run.
class PaperHarness {
public:
    /// `makeSource` creates the live source (on the render thread); it is wrapped in a
    /// CachedFrameSource of `samples` positions.
    PaperHarness(RenderWorker::Factory makeSource, int samples, const LinkProfile& profile);
    ~PaperHarness();
    PaperHarness(const PaperHarness&) = delete;
    PaperHarness& operator=(const PaperHarness&) = delete;

    /// Runs `fn` on the render thread with the cache and waits for it.
    void onSource(const std::function<void(CachedFrameSource&)>& fn);

    /// Settings for a client connecting through the relay.
    ViewerSettings clientSettings() const;
    /// Plays `frames` frames (back and forth along the centerline when it is shorter).
    ClientRun play(const ViewerSettings& settings, int frames);
    /// Runs each pen path as a rotate drag (`intermediate`), or, without intermediate frames,
    /// each pen event as a one-frame drag (a 1 px segment ending at the event: Eq. 1 gives
    /// N = 1, so exactly one frame per pen event, as in the paper's previous method).
    ClientRun drags(const ViewerSettings& settings,
                    const std::vector<std::vector<protocol::PenPosition>>& paths,
                    bool intermediate);
    LinkStats linkStats() const { return relay_->stats(); }
    const LinkProfile& profile() const { return relay_->profile(); }
    /// The relay's one-way delay and jitter from now on (the latency sweep).
    void setLinkDelay(double oneWayDelayS, double jitterS) {
        relay_->setDelay(oneWayDelayS, jitterS);
    }

private:
    std::unique_ptr<RenderWorker> worker_;
    std::unique_ptr<QThread> serverThread_;
    QObject* serverContext_ = nullptr;
    StreamServer* server_ = nullptr;
    std::unique_ptr<LinkRelay> relay_;
    std::string token_;
};

} // namespace wvc::bench
