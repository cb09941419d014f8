#pragma once
/// @file ServePanel.h
/// @brief The workstation's "Serve handheld viewers" panel: start/stop the streaming server
/// in this process, sharing the workstation's study and rendering engine.

#include <QDockWidget>

#include <memory>

class QCheckBox;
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

/// @brief Listen address, port, token and TLS settings, a start/stop button, and the list of
/// connected viewers. Rendering for viewers runs on the UI thread through a RenderWorker bound
/// to the window, so the one OpenGL context serves both and the window stays interactive.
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

signals:
    void servingChanged(bool serving);

private:
    void toggle();
    void refreshViewers();

    WorkstationWindow* window_;
    QLineEdit* address_;
    QSpinBox* port_;
    QLineEdit* token_;
    QCheckBox* tls_;
    QLineEdit* cert_;
    QLineEdit* key_;
    QPushButton* button_;
    QLabel* state_;
    QTableWidget* viewers_;
    QTimer* refresh_;
    std::unique_ptr<RenderWorker> worker_;
    std::unique_ptr<StreamServer> server_;
};

} // namespace wvc
