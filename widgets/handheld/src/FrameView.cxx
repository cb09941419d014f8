#include "wvc/widgets/FrameView.h"

#include "wvc/widgets/QtOverlayPainter.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>

namespace wvc {

FrameView::FrameView(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMouseTracking(false);
    setContextMenuPolicy(Qt::PreventContextMenu); // right-drag zooms; the menu is elsewhere
    setMinimumSize(120, 144);
}

void FrameView::showFrame(const QImage& frame, const OverlayList& overlays,
                          const FrameLayout& layout) {
    frame_ = frame;
    overlays_ = overlays;
    layout_ = layout;
    update();
}

void FrameView::setMessage(const QString& message) {
    message_ = message;
    update();
}

QSize FrameView::sizeHint() const {
    return QSize(layout_.width(), layout_.height());
}

double FrameView::scale() const {
    const double fw = frame_.isNull() ? layout_.width() : frame_.width();
    const double fh = frame_.isNull() ? layout_.height() : frame_.height();
    return std::max(1e-6, std::min(width() / fw, height() / fh));
}

QRectF FrameView::frameRect() const {
    const double s = scale();
    const double fw = (frame_.isNull() ? layout_.width() : frame_.width()) * s;
    const double fh = (frame_.isNull() ? layout_.height() : frame_.height()) * s;
    return QRectF((width() - fw) / 2.0, (height() - fh) / 2.0, fw, fh);
}

QPointF FrameView::toFramePixel(const QPointF& widgetPos) const {
    const QRectF r = frameRect();
    const double s = scale();
    return QPointF((widgetPos.x() - r.x()) / s, (widgetPos.y() - r.y()) / s);
}

void FrameView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), Qt::black);
    const QRectF r = frameRect();
    if (!frame_.isNull()) {
        p.setRenderHint(QPainter::SmoothPixmapTransform, true);
        p.drawImage(r, frame_);
        p.translate(r.topLeft());
        QtOverlayPainter::paint(p, overlays_, scale());
        p.resetTransform();
    }
    if (!message_.isEmpty()) {
        p.setPen(Qt::white);
        QRectF box = rect().adjusted(12, 12, -12, -12);
        p.fillRect(QRectF(box.x(), box.center().y() - 40, box.width(), 80), QColor(0, 0, 0, 170));
        p.drawText(box, Qt::AlignCenter | Qt::TextWordWrap, message_);
    }
}

void FrameView::mousePressEvent(QMouseEvent* event) {
    const QPointF f = toFramePixel(event->localPos());
    const auto view = layout_.viewAt(static_cast<int>(f.x()), static_cast<int>(f.y()));
    if (!view)
        return;
    if (*view != layout_.mainView()) {
        emit smallViewTapped(*view);
        return;
    }
    dragging_ = true;
    const bool zoom =
        event->button() == Qt::RightButton || (event->modifiers() & Qt::ShiftModifier);
    emit dragStarted(f, zoom);
}

void FrameView::mouseMoveEvent(QMouseEvent* event) {
    if (dragging_)
        emit dragMoved(toFramePixel(event->localPos()));
}

void FrameView::mouseReleaseEvent(QMouseEvent* event) {
    if (!dragging_)
        return;
    dragging_ = false;
    emit dragFinished(toFramePixel(event->localPos()));
}

void FrameView::wheelEvent(QWheelEvent* event) {
    const int steps = event->angleDelta().y() / 120;
    if (steps != 0)
        emit wheelZoomed(steps);
}

} // namespace wvc
