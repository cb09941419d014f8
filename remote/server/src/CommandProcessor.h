#pragma once
/// @file CommandProcessor.h
/// @brief Private: the paper's command thread. Commands of every client are queued to it
/// and processed in arrival order: planned into the client's jobs, then the render
/// scheduler is woken.

#include "ClientSession.h"
#include "CommandPlanner.h"
#include "RenderScheduler.h"

#include <QObject>
#include <QThread>

#include <memory>

namespace wvc {

/// @brief Owns the command thread.
class CommandProcessor {
public:
    CommandProcessor(CenterlineStops stops, int maxPendingFrames,
                     std::shared_ptr<RenderScheduler> scheduler,
                     CommandPlanner::MissedRegionAim aim = {},
                     std::function<void(const ViewerBookmark&)> onBookmark = {});
    ~CommandProcessor();
    CommandProcessor(const CommandProcessor&) = delete;
    CommandProcessor& operator=(const CommandProcessor&) = delete;

    /// Queues a command of `session`; thread-safe, in order per caller.
    void submit(std::shared_ptr<ClientSession> session, protocol::Command command);

private:
    CommandPlanner planner_;
    std::shared_ptr<RenderScheduler> scheduler_;
    QThread thread_;
    QObject* anchor_ = nullptr; ///< lives in thread_
};

} // namespace wvc
