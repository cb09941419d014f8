#pragma once
/// @file QtImageConversion.h
/// @brief RgbImage <-> QImage, deep copies (QImage rows are padded to 4 bytes).

#include "wvc/core/RgbImage.h"

#include <QImage>

namespace wvc {

/// An RGB888 QImage holding a copy of `image`.
QImage toQImage(const RgbImage& image);
/// A copy of any QImage as packed RGB8.
RgbImage toRgbImage(const QImage& image);

} // namespace wvc
