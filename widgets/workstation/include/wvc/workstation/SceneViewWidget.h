#pragma once
/// @file SceneViewWidget.h
/// @brief A VTK view (endoscopic or overview) in the workstation whose mouse input drives the
/// shared navigation state instead of VTK's own camera interaction.

#include <QPoint>
#include <QVTKOpenGLNativeWidget.h>

class vtkRenderer;

namespace wvc {

/// @brief QVTKOpenGLNativeWidget showing one renderer. VTK's interactor style is removed;
/// drags, clicks and the wheel are reported as signals in widget pixels so the
/// NavigationController stays the only owner of the camera.
class SceneViewWidget : public QVTKOpenGLNativeWidget {
    Q_OBJECT
public:
    explicit SceneViewWidget(const QString& title, QWidget* parent = nullptr);
    ~SceneViewWidget() override;

    /// Shows `renderer` (replacing the previous one); nullptr shows nothing.
    void setRenderer(vtkRenderer* renderer);
    /// Renders now (the window's renderers with their current cameras).
    void renderNow();
    QString title() const { return title_; }

signals:
    /// Pen drag by (dx, dy) widget pixels; `zoom` for the right button or Shift.
    void dragged(float dx, float dy, bool zoom);
    /// A click without a drag, in widget pixels (y down).
    void clicked(QPoint pos);
    /// A right click without a drag (a right drag zooms), in widget pixels.
    void contextClicked(QPoint pos);
    void wheelZoomed(int steps);

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    QString title_;
    vtkRenderer* renderer_ = nullptr;
    QPoint pressPos_;
    QPoint lastPos_;
    bool pressed_ = false;
    bool moved_ = false;
    bool zoomDrag_ = false;
};

} // namespace wvc
