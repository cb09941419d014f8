#pragma once
/// @file FrameView.h
/// @brief The handheld's frame area: the composed frame scaled to the widget, overlays drawn
/// crisp on top, taps on small views and pen drags on the main view turned into signals.

#include "wvc/core/FrameLayout.h"
#include "wvc/core/Overlay.h"

#include <QImage>
#include <QPointF>
#include <QWidget>

namespace wvc {

/// @brief Shows one composed frame (paper Fig. 3b-g) at a uniform scale that fits the widget.
/// Mouse: a click on a small view emits smallViewTapped; a drag on the main view emits
/// dragStarted/dragMoved/dragFinished in frame pixels (right button or Shift = zoom drag);
/// the wheel emits wheelZoomed.
class FrameView : public QWidget {
    Q_OBJECT
public:
    explicit FrameView(QWidget* parent = nullptr);

    /// Shows `frame` (any QImage format) with `overlays` in frame pixel coordinates.
    void showFrame(const QImage& frame, const OverlayList& overlays, const FrameLayout& layout);
    /// Shows a centred message instead of (or over) the frame; empty clears it.
    void setMessage(const QString& message);

    const QImage& frame() const { return frame_; }
    const FrameLayout& layout() const { return layout_; }
    /// Where the frame is drawn, in widget coordinates.
    QRectF frameRect() const;
    /// Widget position -> frame pixel position (may lie outside the frame).
    QPointF toFramePixel(const QPointF& widgetPos) const;
    QSize sizeHint() const override;

signals:
    void smallViewTapped(wvc::ViewType view);
    void dragStarted(QPointF framePos, bool zoom);
    void dragMoved(QPointF framePos);
    void dragFinished(QPointF framePos);
    void wheelZoomed(int steps);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    double scale() const;

    QImage frame_;
    OverlayList overlays_;
    FrameLayout layout_{FrameSize::Full, ViewType::Endoscopic};
    QString message_;
    bool dragging_ = false;
};

} // namespace wvc
