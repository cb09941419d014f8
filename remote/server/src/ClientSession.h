#pragma once
/// @file ClientSession.h
/// @brief Private: one client's state, shared by the network thread, the command thread and
/// the render thread. Everything mutable is in SessionState, guarded by one mutex.

#include "wvc/core/NavigationState.h"
#include "wvc/protocol/Messages.h"
#include "wvc/server/ServerConfig.h"

#include "ViewerTraffic.h"

#include <atomic>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>

namespace wvc {

/// @brief The per-client settings a command changes and a frame job captures.
struct SessionSettings {
    protocol::FrameSizeMode sizeMode = protocol::FrameSizeMode::Auto;
    std::uint8_t codec = 3;
    std::uint8_t quality = 75;
    ViewType mainView = ViewType::Endoscopic;
    std::uint16_t seriesLength = protocol::kDefaultSeriesLength;
};

/// @brief One entry of a client's ordered output: a frame to render, a CommandDone, or an
/// ErrorReport. Render jobs carry everything the frame needs, captured when planned.
struct FrameJob {
    enum class Kind { Render, Done, Error };
    Kind kind = Kind::Render;
    NavigationState state;       ///< Render: what to render
    protocol::Frame meta;        ///< Render: every Frame field except index, size and payload
    protocol::CommandDone done;  ///< Done
    protocol::ErrorReport error; ///< Error
};

/// @brief A rendered frame's navigation state, kept for Pause (rollback).
struct HistoryEntry {
    NavigationState state;
    std::uint32_t stateId = 1;
};

/// @brief The mutable part of a session (guarded by ClientSession::mutex).
struct SessionState {
    std::uint32_t clientId = 0; ///< the session's id (for what it hands on, e.g. bookmarks)
    SessionSettings settings;
    NavigationState planned;          ///< state after the last planned frame
    std::uint32_t plannedStateId = 1; ///< id of `planned`
    std::uint32_t nextStateId = 2;
    std::uint32_t nextSeriesId = 1;
    std::deque<FrameJob> jobs; ///< ordered output not yet produced
    int pendingRenderJobs = 0;
    // Render side.
    std::uint32_t nextFrameIndex = 1;
    std::uint32_t lastFrameIndex = 0;
    std::map<std::uint32_t, HistoryEntry> history;
    HistoryEntry lastRendered;
    std::uint32_t framesForCommand = 0; ///< frames sent since the last CommandDone
};

/// @brief One client: identity, shared state, and the send backlog used for backpressure.
class ClientSession {
public:
    /// `features`: the Hello's kFeature* bits.
    ClientSession(std::uint32_t id, const protocol::Secret& secret, SessionSettings settings,
                  NavigationState start, const ServerLimits& limits, std::uint8_t features = 0);

    std::uint32_t id() const { return id_; }
    /// The client asked for ReadingStatus messages (protocol::kFeatureReading).
    bool wantsReading() const { return (features_ & protocol::kFeatureReading) != 0; }
    const protocol::Secret& secret() const { return secret_; }
    const ServerLimits& limits() const { return limits_; }

    /// Runs f(state) under the session's lock.
    template <class F> auto withState(F&& f) {
        std::lock_guard<std::mutex> lock(mutex_);
        return f(state_);
    }

    /// True when the render worker may take a job now (not closed, not backpressured).
    bool hasReadyJob();
    /// Takes the next job if hasReadyJob().
    bool popJob(FrameJob& out);
    /// Records a rendered frame: assigns its index and remembers its state.
    std::uint32_t commitFrame(const NavigationState& state, std::uint32_t stateId);

    /// Bytes produced by the render worker and not yet written to the socket.
    std::atomic<std::int64_t> inFlightBytes{0};
    /// The socket's own unsent bytes, updated by the network thread.
    std::atomic<std::int64_t> socketBacklog{0};
    /// Frames produced by the render worker and not yet handed to the socket.
    std::atomic<int> inFlightFrames{0};
    /// Frames handed to the socket and not yet all taken by the kernel (network thread).
    std::atomic<int> socketFrames{0};
    /// Commands submitted to the command thread and not processed yet.
    std::atomic<int> queuedCommands{0};
    std::atomic<bool> closed{false};
    /// Frames handed to the network thread for this client (ViewerStatus).
    ViewerTraffic traffic;
    /// The reading status last sent to this client (render thread only).
    std::optional<protocol::ReadingStatus> lastReadingSent;

    std::int64_t backlog() const { return inFlightBytes.load() + socketBacklog.load(); }
    int backlogFrames() const { return inFlightFrames.load() + socketFrames.load(); }
    /// Over either send limit: no rendering for this client until it reads.
    bool backpressured() const {
        return backlog() >= limits_.sendQueueBytes || backlogFrames() >= limits_.maxUnsentFrames;
    }

private:
    const std::uint32_t id_;
    const protocol::Secret secret_;
    const ServerLimits limits_;
    const std::uint8_t features_;
    std::mutex mutex_;
    SessionState state_;
};

} // namespace wvc
