#pragma once
/// @file RenderScheduler.h
/// @brief Private: shares the one RenderWorker among all sessions, round-robin, one job at a
/// time, skipping clients whose send backlog is full (backpressure). Each step is one task
/// posted to the worker, so a shared (UI) thread stays responsive between frames.

#include "ClientSession.h"
#include "FrameEncoder.h"

#include "wvc/server/RenderWorker.h"

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace wvc {

/// @brief Round-robin frame scheduler over the sessions.
class RenderScheduler : public std::enable_shared_from_this<RenderScheduler> {
public:
    /// Called on the render thread with a client's complete message bytes.
    using Deliver = std::function<void(std::uint32_t clientId,
                                       std::shared_ptr<const std::vector<std::uint8_t>>)>;

    RenderScheduler(RenderWorker& worker, Deliver deliver);

    void add(std::shared_ptr<ClientSession> session);
    /// Drops closed sessions (they are also skipped until then).
    void prune();
    /// There may be work (new jobs, or a backlog went down). Thread-safe.
    void wake();
    /// No delivery after this returns (waits for a job in progress).
    void shutdown();

private:
    void runOne(FrameSource& source);
    std::shared_ptr<ClientSession> pickNext();
    bool anyReady();
    void process(ClientSession& session, FrameJob& job, FrameSource& source);
    /// Encodes and hands over a message (a Frame is counted in the session's traffic).
    void deliverMessage(ClientSession& session, const protocol::Message& message);
    /// After a frame: the source's reading, to clients that asked for it, when it changed.
    void deliverReading(ClientSession& session, const FrameSource& source);

    RenderWorker& worker_;
    Deliver deliver_;
    std::mutex sessionsMutex_;
    std::vector<std::shared_ptr<ClientSession>> sessions_;
    std::size_t next_ = 0;
    std::atomic<bool> scheduled_{false};
    std::mutex activeMutex_; ///< held while a job is processed
    bool stopped_ = false;   ///< guarded by activeMutex_
    FrameEncoder encoder_;   ///< render thread only
};

} // namespace wvc
