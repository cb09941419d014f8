#pragma once
/// @file SliceImageWidget.h
/// @brief A slice view on the workstation: the slice image scaled to fit, the camera marker,
/// the reader's marks (findings, rulers, the correlation crosshair), the patient orientation
/// letters and a title; clicks in image pixels, drags for window/level, the wheel to scroll.

#include "wvc/core/Overlay.h"

#include <QImage>
#include <QPointF>
#include <QWidget>

namespace wvc {

/// @brief Paints one slice image with a crosshair marker at the camera position. A left click
/// (press and release without moving) emits clicked() with the image pixel under the cursor;
/// a left drag emits windowLevelDragged (right/left: wider/narrower window, down/up: higher/lower
/// level); the wheel emits scrolled (slices towards the viewer for positive steps).
class SliceImageWidget : public QWidget {
    Q_OBJECT
public:
    explicit SliceImageWidget(const QString& title, QWidget* parent = nullptr);

    /// Shows `image` with the marker at `markerPixel` (image pixels, y down).
    void showSlice(const QImage& image, const QPointF& markerPixel);
    /// The reader's marks in image pixels (MarkOverlays), drawn over the slice.
    void setMarks(const OverlayList& marks);
    /// The patient directions at the image's left, right, top and bottom edges ("R", "L", ...).
    void setOrientationLetters(const QString& left, const QString& right, const QString& top,
                               const QString& bottom);
    /// A second line under the title (window/level, offset).
    void setCaption(const QString& caption);
    const QImage& image() const { return image_; }
    const OverlayList& marks() const { return marks_; }
    QString title() const { return title_; }
    QString orientationLetters() const {
        return letters_[0] + letters_[1] + letters_[2] + letters_[3];
    }
    QSize sizeHint() const override { return QSize(256, 256); }
    /// Widget position -> image pixel.
    QPointF toImagePixel(const QPointF& widgetPos) const;
    /// Image pixel -> widget position (tests drive clicks with it).
    QPointF toWidgetPos(const QPointF& imagePixel) const;

signals:
    void clicked(QPointF imagePixel);
    void windowLevelDragged(int dx, int dy);
    void scrolled(int steps);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    QRectF imageRect() const;
    void paintLetters(QPainter& p, const QRectF& r);

    QString title_;
    QString caption_;
    QImage image_;
    QPointF marker_;
    OverlayList marks_;
    QString letters_[4];
    QPoint pressPos_, lastPos_;
    bool pressed_ = false;
    bool dragged_ = false;
};

} // namespace wvc
