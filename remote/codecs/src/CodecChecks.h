#pragma once
/// @file CodecChecks.h
/// @brief Argument checks shared by the codecs (private to codecs).

#include "wvc/codecs/ImageCodec.h"
#include "wvc/core/Error.h"

#include <string>

namespace wvc::codecs {

/// Throws InputError unless `image` is non-empty, consistent and within kMaxCodecImageSide.
inline void checkEncodable(const RgbImage& image, const char* codec) {
    if (image.width <= 0 || image.height <= 0 || image.width > kMaxCodecImageSide ||
        image.height > kMaxCodecImageSide ||
        image.pixels.size() != static_cast<size_t>(image.width) * image.height * 3)
        throw InputError(std::string(codec) + ": cannot encode a " + std::to_string(image.width) +
                         "x" + std::to_string(image.height) + " image with " +
                         std::to_string(image.pixels.size()) + " bytes");
}

/// Throws ProtocolError unless the expected size is one a decoder may allocate.
inline void checkExpectedSize(int width, int height, const char* codec) {
    if (width <= 0 || height <= 0 || width > kMaxCodecImageSide || height > kMaxCodecImageSide)
        throw ProtocolError(std::string(codec) + ": frame size " + std::to_string(width) + "x" +
                            std::to_string(height) + " is out of range");
}

/// Bytes of a packed RGB8 image.
inline size_t rgbBytes(int width, int height) {
    return static_cast<size_t>(width) * height * 3;
}

} // namespace wvc::codecs
