#pragma once
/// @file HandheldWindow.h
/// @brief The handheld viewer (paper Fig. 3b-g): the composed frame with overlays, the
/// control panel, and the session with the server behind them.

#include "wvc/client/DecodedFrame.h"
#include "wvc/client/ViewerError.h"
#include "wvc/client/ViewerSettings.h"

#include <QElapsedTimer>
#include <QPointF>
#include <QVector>
#include <QWidget>

class QTimer;

namespace wvc {

class ControlPanel;
class HandheldBookmarks;
class FrameView;
class ReconnectingSession;
class RemoteSession;

/// @brief 480x640 (VGA) or 240x320 (QVGA) viewer window. Taps on a small view make it the
/// main view; drags on the main view go to the server as pen positions (it generates the
/// intermediate frames); play/pause, direction, flip, frame size and series length come from
/// the control panel. After a dropped connection it reconnects with backoff and resumes
/// where it was: camera, direction, flip, main view, frame size, series length and codec
/// (ReconnectingSession).
class HandheldWindow : public QWidget {
    Q_OBJECT
public:
    enum class Screen { Vga, Qvga };
    explicit HandheldWindow(Screen screen = Screen::Vga, QWidget* parent = nullptr);
    ~HandheldWindow() override;

    /// Connects to the server in `settings` (and remembers it as the last server).
    void connectTo(const ViewerSettings& settings);
    void setRgb565(bool on);
    bool rgb565() const { return rgb565_; }
    FrameView* frameView() const { return view_; }
    ControlPanel* controlPanel() const { return panel_; }
    HandheldBookmarks* bookmarks() const { return bookmarks_; }
    /// The current session (it is replaced on each reconnect; null before connectTo).
    RemoteSession* session() const;
    /// The reconnecting session behind session().
    ReconnectingSession* connection() const { return viewer_; }
    /// What the window shows as its error or status message (empty when none).
    QString message() const { return message_; }
    /// The frame on screen as drawn (image after RGB565 if on), without overlays.
    DecodedFramePtr currentFrame() const { return current_; }

signals:
    void frameDisplayed(wvc::DecodedFramePtr frame);
    void connectionFailed(const QString& message);

protected:
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    void wireSession(RemoteSession* session);
    void wirePanel();
    void wireView();
    /// The session when it is ready for commands, else null.
    RemoteSession* live() const;
    void onFrame(DecodedFramePtr frame);
    void onFailed(ViewerErrorKind kind, const QString& message);
    void onReconnecting(int attempt, int delayMs, const QString& why);
    void onReady();
    void flushDrag(bool penUp);
    void showMessage(const QString& message);
    void updateStatus();
    double toFullFrame() const;

    Screen screen_;
    ViewerSettings settings_;
    ReconnectingSession* viewer_;
    FrameView* view_;
    ControlPanel* panel_;
    HandheldBookmarks* bookmarks_; ///< "Bookmark this view" (context menu, key B)
    QTimer* dragTimer_;
    QVector<QPointF> dragPoints_;
    bool dragZoom_ = false;
    bool rgb565_ = false;
    DecodedFramePtr current_;
    QString message_;
    QElapsedTimer clock_;
    QVector<qint64> shownAtMs_; ///< when the last few frames were shown (for the fps)
};

} // namespace wvc
