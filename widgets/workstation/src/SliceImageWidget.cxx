#include "wvc/workstation/SliceImageWidget.h"

#include "wvc/rendering/NavigationMarkColors.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace wvc {

SliceImageWidget::SliceImageWidget(const QString& title, QWidget* parent)
    : QWidget(parent), title_(title) {
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMinimumSize(128, 128);
    setCursor(Qt::CrossCursor);
    setToolTip(tr("%1: click to jump to the nearest centerline position").arg(title));
}

void SliceImageWidget::showSlice(const QImage& image, const QPointF& markerPixel) {
    image_ = image;
    marker_ = markerPixel;
    update();
}

QRectF SliceImageWidget::imageRect() const {
    if (image_.isNull())
        return QRectF(rect());
    const double s = std::min(width() / double(image_.width()), height() / double(image_.height()));
    const double w = image_.width() * s, h = image_.height() * s;
    return QRectF((width() - w) / 2.0, (height() - h) / 2.0, w, h);
}

QPointF SliceImageWidget::toImagePixel(const QPointF& widgetPos) const {
    const QRectF r = imageRect();
    if (image_.isNull() || r.width() <= 0)
        return {};
    const double s = r.width() / image_.width();
    return QPointF((widgetPos.x() - r.x()) / s, (widgetPos.y() - r.y()) / s);
}

void SliceImageWidget::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), Qt::black);
    const QRectF r = imageRect();
    if (!image_.isNull()) {
        p.setRenderHint(QPainter::SmoothPixmapTransform, true);
        p.drawImage(r, image_);
        p.setRenderHint(QPainter::Antialiasing, true);
        const double s = r.width() / image_.width();
        const QPointF c(r.x() + marker_.x() * s, r.y() + marker_.y() * s);
        constexpr OverlayColor cam = NavigationMarkColors::kSliceCamera;
        p.setPen(QPen(QColor(cam.r, cam.g, cam.b), 1.5));
        p.drawLine(QPointF(c.x() - 8, c.y()), QPointF(c.x() - 3, c.y()));
        p.drawLine(QPointF(c.x() + 3, c.y()), QPointF(c.x() + 8, c.y()));
        p.drawLine(QPointF(c.x(), c.y() - 8), QPointF(c.x(), c.y() - 3));
        p.drawLine(QPointF(c.x(), c.y() + 3), QPointF(c.x(), c.y() + 8));
    }
    p.setPen(QColor(200, 200, 200));
    p.drawText(rect().adjusted(6, 4, -6, -4), Qt::AlignTop | Qt::AlignLeft, title_);
}

void SliceImageWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton && !image_.isNull())
        emit clicked(toImagePixel(event->localPos()));
}

} // namespace wvc
