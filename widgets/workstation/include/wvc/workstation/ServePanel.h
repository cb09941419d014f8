#pragma once
/// @file ServePanel.h
/// @brief The workstation's "Serve handheld viewers" panel: start/stop the streaming server
/// in this process, sharing the workstation's study and rendering engine.

#include "wvc/server/ServerConfig.h"
#include "wvc/server/ViewerStatus.h"

#include <QDockWidget>

#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTimer;

namespace wvc {

class RenderWorker;
class StreamServer;
class WorkstationWindow;

/// @brief Listen address, port, token and TLS settings, the frame size and codec new viewers
/// get, a start/stop button, and the table of connected viewers (codec, frame size, frames,
/// frame rate, size per frame). Settings persist in QSettings ("serve/..."). Rendering for viewers
/// runs on the UI thread through a RenderWorker bound to the window, so the one OpenGL context
/// serves both and the window stays interactive.
class ServePanel : public QDockWidget {
    Q_OBJECT
public:
    explicit ServePanel(WorkstationWindow* window);
    ~ServePanel() override;

    /// Starts serving the open study; returns an empty string or the reason it failed.
    QString startServing();
    void stopServing();
    bool isServing() const { return server_ != nullptr; }
    /// `listening on ADDR:PORT token T` while serving.
    QString readyLine() const;
    int viewerCount() const;
    /// The connected viewers as the table shows them (empty when not serving).
    std::vector<ViewerStatus> viewers() const;
    /// Refreshes the viewer table now (the timer does it every second while serving).
    void refreshViewers();

signals:
    void servingChanged(bool serving);
    /// A viewer flagged the view on its screen (the protocol's Bookmark), on the UI thread.
    void viewerBookmarked(const wvc::ViewerBookmark& bookmark);

private:
    void toggle();
    void buildViewerSettings(QFormLayout* form);
    void buildViewerTable();
    ViewerDefaults viewerDefaults() const;
    void rememberSettings() const;
    /// Address, token and viewer count while serving, "not serving" otherwise.
    QString servingText(std::size_t viewers) const;
    /// The settings can change only while not serving (cert and key only with TLS).
    void setSettingsEnabled(bool enabled);

    WorkstationWindow* window_;
    QLineEdit* address_;
    QSpinBox* port_;
    QLineEdit* token_;
    QCheckBox* tls_;
    QLineEdit* cert_;
    QLineEdit* key_;
    QComboBox* frameSize_; ///< "viewer's choice", full, half, auto
    QComboBox* codec_;     ///< "viewer's choice", then the eight codecs
    QPushButton* button_;
    QLabel* state_;
    QTableWidget* viewers_;
    QTimer* refresh_;
    std::unique_ptr<RenderWorker> worker_;
    std::unique_ptr<StreamServer> server_;
};

} // namespace wvc
