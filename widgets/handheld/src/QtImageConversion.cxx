#include "wvc/widgets/QtImageConversion.h"

#include <algorithm>

namespace wvc {

QImage toQImage(const RgbImage& image) {
    QImage out(image.width, image.height, QImage::Format_RGB888);
    for (int y = 0; y < image.height; ++y)
        std::copy(image.row(y), image.row(y) + image.width * 3, out.scanLine(y));
    return out;
}

RgbImage toRgbImage(const QImage& in) {
    const QImage img = in.convertToFormat(QImage::Format_RGB888);
    RgbImage out(img.width(), img.height());
    for (int y = 0; y < img.height(); ++y)
        std::copy(img.constScanLine(y), img.constScanLine(y) + img.width() * 3, out.row(y));
    return out;
}

} // namespace wvc
