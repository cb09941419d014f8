#pragma once
/// @file CommandPlanner.h
/// @brief Private: turns one command into a session's ordered jobs (paper sections 4 and 5):
/// series along the centerline, rollback on pause, intermediate drag frames, auto size.
/// Pure logic on SessionState; the caller holds the session's lock.

#include "ClientSession.h"

#include "wvc/server/ViewerBookmark.h"

#include <functional>
#include <optional>

namespace wvc {

/// @brief Plans the frames and results of commands for one session.
class CommandPlanner {
public:
    /// The state that shows the reading's next missed region, from a given state (empty: the
    /// server keeps no reading). Called on the command thread.
    using MissedRegionAim = std::function<std::optional<NavigationState>(const NavigationState&)>;

    /// Plays and the end-of-path flag move between `stops`; a Step command's index is kept.
    CommandPlanner(CenterlineStops stops, int maxPendingFrames, MissedRegionAim aim = {},
                   std::function<void(const ViewerBookmark&)> onBookmark = {})
        : stops_(std::move(stops)), maxPendingFrames_(maxPendingFrames), aim_(std::move(aim)),
          onBookmark_(std::move(onBookmark)) {}

    /// Appends the jobs of `command` to `s.jobs` and updates the planned state/settings.
    void plan(SessionState& s, const protocol::Command& command) const;

private:
    void planPlay(SessionState& s, const protocol::Command& c) const;
    void planPause(SessionState& s, const protocol::Command& c) const;
    void planDrag(SessionState& s, const protocol::Command& c) const;
    void planStill(SessionState& s, const protocol::Command& c) const;
    void planBookmark(SessionState& s, const protocol::Command& c) const;
    void planNextMissed(SessionState& s, const protocol::Command& c) const;
    bool applySetting(SessionState& s, const protocol::Command& c) const;
    bool reserveFrames(SessionState& s, const protocol::Command& c, std::size_t count) const;

    /// A render job for the planned state with the session's settings.
    FrameJob renderJob(const SessionState& s, const protocol::Command& c, bool still) const;
    void pushFrames(SessionState& s, std::vector<FrameJob> frames, std::uint32_t seriesId) const;
    void pushDone(SessionState& s, const protocol::Command& c,
                  protocol::CommandStatus status) const;
    void pushError(SessionState& s, const protocol::Command& c, protocol::ErrorCode code,
                   const std::string& text) const;
    void changeState(SessionState& s) const { s.plannedStateId = s.nextStateId++; }
    bool atEnd(const NavigationState& state) const;

    CenterlineStops stops_;
    int maxPendingFrames_;
    MissedRegionAim aim_;
    std::function<void(const ViewerBookmark&)> onBookmark_;
};

} // namespace wvc
