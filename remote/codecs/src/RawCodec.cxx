/// @file RawCodec.cxx
#include "RawCodec.h"

#include "CodecChecks.h"

#include <algorithm>

namespace wvc::codecs {

std::vector<std::uint8_t> RawCodec::encode(const RgbImage& image) {
    checkEncodable(image, "raw");
    return image.pixels;
}

RgbImage RawCodec::decode(const std::uint8_t* data, std::size_t size, int expectedWidth,
                          int expectedHeight) {
    checkExpectedSize(expectedWidth, expectedHeight, "raw");
    if (size != rgbBytes(expectedWidth, expectedHeight))
        throw ProtocolError("raw: payload has " + std::to_string(size) + " bytes, expected " +
                            std::to_string(rgbBytes(expectedWidth, expectedHeight)));
    RgbImage image(expectedWidth, expectedHeight);
    std::copy(data, data + size, image.pixels.begin());
    return image;
}

} // namespace wvc::codecs
