#include "CommandProcessor.h"

#include <QMetaObject>

namespace wvc {

CommandProcessor::CommandProcessor(CenterlineStops stops, int maxPendingFrames,
                                   std::shared_ptr<RenderScheduler> scheduler,
                                   CommandPlanner::MissedRegionAim aim,
                                   std::function<void(const ViewerBookmark&)> onBookmark)
    : planner_(std::move(stops), maxPendingFrames, std::move(aim), std::move(onBookmark)),
      scheduler_(std::move(scheduler)) {
    thread_.setObjectName("wvc-commands");
    anchor_ = new QObject;
    anchor_->moveToThread(&thread_);
    thread_.start();
}

CommandProcessor::~CommandProcessor() {
    thread_.quit();
    thread_.wait();
    delete anchor_;
}

void CommandProcessor::submit(std::shared_ptr<ClientSession> session, protocol::Command command) {
    ++session->queuedCommands;
    QMetaObject::invokeMethod(
        anchor_,
        [this, session = std::move(session), command = std::move(command)] {
            --session->queuedCommands;
            if (session->closed.load())
                return;
            session->withState([&](SessionState& state) { planner_.plan(state, command); });
            scheduler_->wake();
        },
        Qt::QueuedConnection);
}

} // namespace wvc
