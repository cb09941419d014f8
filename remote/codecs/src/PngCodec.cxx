/// @file PngCodec.cxx
#include "PngCodec.h"

#include "CodecChecks.h"
#include "PngBuffer.h"

namespace wvc::codecs {

std::vector<std::uint8_t> PngCodec::encode(const RgbImage& image) {
    checkEncodable(image, "png");
    return encodePngRgb(image, level_);
}

RgbImage PngCodec::decode(const std::uint8_t* data, std::size_t size, int expectedWidth,
                          int expectedHeight) {
    checkExpectedSize(expectedWidth, expectedHeight, "png");
    return decodePngRgb(data, size, expectedWidth, expectedHeight);
}

} // namespace wvc::codecs
