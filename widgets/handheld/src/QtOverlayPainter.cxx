#include "wvc/widgets/QtOverlayPainter.h"

#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QPen>

namespace wvc {

namespace {
QColor toQColor(const OverlayColor& c) {
    return QColor(c.r, c.g, c.b, c.a);
}

QRectF clipRect(const OverlayClip& c, double scale) {
    return QRectF(c.x * scale, c.y * scale, c.width * scale, c.height * scale);
}

void paintPolyline(QPainter& p, const OverlayPolyline& line, double scale) {
    if (line.points.size() < 2)
        return;
    QPainterPath path(QPointF(line.points[0][0] * scale, line.points[0][1] * scale));
    for (size_t i = 1; i < line.points.size(); ++i)
        path.lineTo(line.points[i][0] * scale, line.points[i][1] * scale);
    QPen pen(toQColor(line.color), std::max(1.0, line.width * scale));
    pen.setCapStyle(Qt::RoundCap);
    pen.setJoinStyle(Qt::RoundJoin);
    p.setClipRect(clipRect(line.clip, scale));
    p.strokePath(path, pen);
}

void paintMarker(QPainter& p, const OverlayMarker& m, double scale) {
    const QPointF c(m.x * scale, m.y * scale);
    const double s = m.size * scale;
    p.setClipRect(clipRect(m.clip, scale));
    QPen pen(toQColor(m.color), std::max(1.0, 1.5 * scale));
    p.setPen(pen);
    switch (m.shape) {
    case OverlayMarker::Shape::Cross:
        p.drawLine(QPointF(c.x() - s, c.y()), QPointF(c.x() + s, c.y()));
        p.drawLine(QPointF(c.x(), c.y() - s), QPointF(c.x(), c.y() + s));
        break;
    case OverlayMarker::Shape::Circle:
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(c, s, s);
        break;
    case OverlayMarker::Shape::Dot:
        p.setBrush(toQColor(m.color));
        p.drawEllipse(c, s, s);
        break;
    }
}
} // namespace

void QtOverlayPainter::paint(QPainter& painter, const OverlayList& overlays, double scale) {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    for (const auto& line : overlays.polylines)
        paintPolyline(painter, line, scale);
    for (const auto& marker : overlays.markers)
        paintMarker(painter, marker, scale);
    painter.restore();
}

QImage QtOverlayPainter::burnIn(const QImage& frame, const OverlayList& overlays) {
    QImage out = frame.convertToFormat(QImage::Format_RGB32);
    QPainter painter(&out);
    paint(painter, overlays, 1.0);
    painter.end();
    return out;
}

} // namespace wvc
