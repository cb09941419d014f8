#pragma once
/// @file SliceImageWidget.h
/// @brief A slice view on the workstation: the slice image scaled to fit, the camera marker,
/// a title, and clicks reported in image pixels.

#include <QImage>
#include <QPointF>
#include <QWidget>

namespace wvc {

/// @brief Paints one slice image with a crosshair marker at the camera position. A left click
/// emits clicked() with the image pixel under the cursor (the window jumps there).
class SliceImageWidget : public QWidget {
    Q_OBJECT
public:
    explicit SliceImageWidget(const QString& title, QWidget* parent = nullptr);

    /// Shows `image` with the marker at `markerPixel` (image pixels, y down).
    void showSlice(const QImage& image, const QPointF& markerPixel);
    const QImage& image() const { return image_; }
    QString title() const { return title_; }
    QSize sizeHint() const override { return QSize(256, 256); }
    /// Widget position -> image pixel.
    QPointF toImagePixel(const QPointF& widgetPos) const;

signals:
    void clicked(QPointF imagePixel);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

private:
    QRectF imageRect() const;

    QString title_;
    QImage image_;
    QPointF marker_;
};

} // namespace wvc
