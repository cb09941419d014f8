#include "wvc/workstation/SliceImageWidget.h"

#include "wvc/rendering/NavigationMarkColors.h"
#include "wvc/widgets/QtOverlayPainter.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>

namespace wvc {

SliceImageWidget::SliceImageWidget(const QString& title, QWidget* parent)
    : QWidget(parent), title_(title) {
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMinimumSize(128, 128);
    setCursor(Qt::CrossCursor);
    setToolTip(tr("%1: click to look at the point from the nearest centerline position, drag "
                  "for window/level, wheel to scroll")
                   .arg(title));
}

void SliceImageWidget::showSlice(const QImage& image, const QPointF& markerPixel) {
    image_ = image;
    marker_ = markerPixel;
    update();
}

void SliceImageWidget::setMarks(const OverlayList& marks) {
    marks_ = marks;
    update();
}

void SliceImageWidget::setOrientationLetters(const QString& left, const QString& right,
                                             const QString& top, const QString& bottom) {
    letters_[0] = left;
    letters_[1] = right;
    letters_[2] = top;
    letters_[3] = bottom;
    update();
}

void SliceImageWidget::setCaption(const QString& caption) {
    caption_ = caption;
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

QPointF SliceImageWidget::toWidgetPos(const QPointF& imagePixel) const {
    const QRectF r = imageRect();
    const double s = image_.isNull() ? 1.0 : r.width() / image_.width();
    return QPointF(r.x() + imagePixel.x() * s, r.y() + imagePixel.y() * s);
}

void SliceImageWidget::paintLetters(QPainter& p, const QRectF& r) {
    QFont font = p.font();
    font.setBold(true);
    p.setFont(font);
    p.setPen(QColor(255, 230, 120));
    const int m = 4;
    p.drawText(r.adjusted(m, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter, letters_[0]);
    p.drawText(r.adjusted(0, 0, -m, 0), Qt::AlignRight | Qt::AlignVCenter, letters_[1]);
    p.drawText(r.adjusted(0, m + 14, 0, 0), Qt::AlignHCenter | Qt::AlignTop, letters_[2]);
    p.drawText(r.adjusted(0, 0, 0, -m), Qt::AlignHCenter | Qt::AlignBottom, letters_[3]);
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
        p.save();
        p.translate(r.topLeft());
        QtOverlayPainter::paint(p, marks_, s);
        p.restore();
        paintLetters(p, r);
    }
    p.setPen(QColor(200, 200, 200));
    p.setFont(font());
    p.drawText(rect().adjusted(6, 4, -6, -4), Qt::AlignTop | Qt::AlignLeft,
               caption_.isEmpty() ? title_ : title_ + "  " + caption_);
}

void SliceImageWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || image_.isNull())
        return;
    pressed_ = true;
    dragged_ = false;
    pressPos_ = lastPos_ = event->pos();
}

void SliceImageWidget::mouseMoveEvent(QMouseEvent* event) {
    if (!pressed_)
        return;
    if (!dragged_ && (event->pos() - pressPos_).manhattanLength() < 4)
        return;
    dragged_ = true;
    const QPoint d = event->pos() - lastPos_;
    lastPos_ = event->pos();
    emit windowLevelDragged(d.x(), d.y());
}

void SliceImageWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (pressed_ && !dragged_ && event->button() == Qt::LeftButton)
        emit clicked(toImagePixel(event->localPos()));
    pressed_ = false;
}

void SliceImageWidget::wheelEvent(QWheelEvent* event) {
    const int steps = event->angleDelta().y() / 120;
    if (steps != 0)
        emit scrolled(steps);
}

} // namespace wvc
