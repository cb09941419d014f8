#pragma once
/// @file HandheldBookmarks.h
/// @brief "Bookmark this view" on the handheld: flags the frame on screen for the
/// radiologist's findings list on the workstation (the protocol's Bookmark command).

#include <QObject>

class QAction;

namespace wvc {

class ControlPanel;
class RemoteSession;
namespace protocol {
struct CommandDone;
}

/// @brief The bookmark action of a handheld window (context menu, key B): sends the frame on
/// screen as a bookmark and says in the status line when the server has taken it.
class HandheldBookmarks : public QObject {
    Q_OBJECT
public:
    /// Adds its action to `window` (so the key works) and reports in `panel`'s status line.
    HandheldBookmarks(QWidget* window, ControlPanel* panel);

    QAction* action() const { return action_; }
    /// The session the bookmarks go to (nullptr: the action is disabled).
    void setSession(RemoteSession* session);
    /// Bookmarks the frame on screen; false when there is none (or no session).
    bool bookmarkNow();

signals:
    /// The server answered a bookmark: `exact` when it knew the frame.
    void bookmarked(bool exact);

private:
    void onDone(const protocol::CommandDone& done);

    QAction* action_;
    ControlPanel* panel_;
    RemoteSession* session_ = nullptr;
};

} // namespace wvc
