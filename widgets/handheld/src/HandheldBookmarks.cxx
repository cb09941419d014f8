#include "wvc/widgets/HandheldBookmarks.h"

#include "wvc/client/RemoteSession.h"
#include "wvc/widgets/ControlPanel.h"

#include <QAction>
#include <QWidget>

namespace wvc {

HandheldBookmarks::HandheldBookmarks(QWidget* window, ControlPanel* panel)
    : QObject(window), action_(new QAction(tr("Bookmark this view for the workstation"), window)),
      panel_(panel) {
    action_->setObjectName("bookmarkView");
    action_->setShortcut(QKeySequence(Qt::Key_B));
    action_->setEnabled(false);
    window->addAction(action_);
    connect(action_, &QAction::triggered, this, [this] {
        if (!bookmarkNow())
            panel_->setStatus(tr("nothing to bookmark yet"));
    });
}

void HandheldBookmarks::setSession(RemoteSession* session) {
    session_ = session;
    action_->setEnabled(session != nullptr);
    if (session)
        connect(session, &RemoteSession::commandFinished, this, &HandheldBookmarks::onDone);
}

bool HandheldBookmarks::bookmarkNow() {
    return session_ && session_->isReady() && session_->bookmark();
}

void HandheldBookmarks::onDone(const protocol::CommandDone& done) {
    if (done.kind != protocol::CommandKind::Bookmark)
        return;
    const bool exact = done.status == protocol::CommandStatus::Ok;
    panel_->setStatus(exact ? tr("view bookmarked for the workstation")
                            : tr("bookmarked the last view sent"));
    emit bookmarked(exact);
}

} // namespace wvc
