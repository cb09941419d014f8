#pragma once
/// @file ViewOverlayWidget.h
/// @brief A transparent layer over a 3D view of the workstation that draws the reader's
/// marks (findings, rulers) as vectors, in the view's pixels.

#include "wvc/core/Overlay.h"

#include <QWidget>

namespace wvc {

/// @brief Covers its parent (kept to its size), lets every mouse event through to it, and
/// paints an OverlayList with QtOverlayPainter.
class ViewOverlayWidget : public QWidget {
    Q_OBJECT
public:
    explicit ViewOverlayWidget(QWidget* view);
    void setOverlays(const OverlayList& overlays);
    const OverlayList& overlays() const { return overlays_; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void paintEvent(QPaintEvent* event) override;

private:
    OverlayList overlays_;
};

} // namespace wvc
