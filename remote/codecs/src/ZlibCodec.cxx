/// @file ZlibCodec.cxx
#include "ZlibCodec.h"

#include "CodecChecks.h"
#include "wvc/codecs/Zlib.h"

namespace wvc::codecs {

std::vector<std::uint8_t> ZlibCodec::encode(const RgbImage& image) {
    checkEncodable(image, "zlib");
    return zlibCompress(image.pixels.data(), image.pixels.size(), level_);
}

RgbImage ZlibCodec::decode(const std::uint8_t* data, std::size_t size, int expectedWidth,
                           int expectedHeight) {
    checkExpectedSize(expectedWidth, expectedHeight, "zlib");
    const size_t expected = rgbBytes(expectedWidth, expectedHeight);
    RgbImage image;
    image.pixels = zlibDecompress(data, size, expected);
    if (image.pixels.size() != expected)
        throw ProtocolError("zlib: payload inflates to " + std::to_string(image.pixels.size()) +
                            " bytes, expected " + std::to_string(expected));
    image.width = expectedWidth;
    image.height = expectedHeight;
    return image;
}

} // namespace wvc::codecs
