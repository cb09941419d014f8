/// @file FsCodec.cxx
#include "FsCodec.h"

#include "ByteReader.h"
#include "ByteWriter.h"
#include "CodecChecks.h"
#include "PngBuffer.h"

namespace wvc::codecs {

std::vector<std::uint8_t> FsCodec::encode(const RgbImage& image) {
    checkEncodable(image, asPng_ ? "fs-png" : "fs");
    histogram_.clear();
    const size_t pixelCount = static_cast<size_t>(image.width) * image.height;
    const std::uint8_t* p = image.pixels.data();
    for (size_t i = 0; i < pixelCount; ++i, p += 3)
        histogram_.add(p[0], p[1], p[2]);
    const Palette palette = histogram_.build(256);
    NearestColorCache nearest(palette);
    dither_.dither(image, palette, nearest, indices_);
    if (asPng_)
        return encodePngPalette(indices_.data(), image.width, image.height, palette, level_);
    std::vector<std::uint8_t> out;
    out.reserve(2 + palette.size() * 3 + indices_.size());
    ByteWriter w(out);
    w.u16(static_cast<std::uint16_t>(palette.size()));
    for (const PaletteColor& c : palette)
        w.bytes(c.data(), 3);
    w.bytes(indices_.data(), indices_.size());
    return out;
}

RgbImage FsCodec::decodePlain(const std::uint8_t* data, std::size_t size, int width,
                              int height) const {
    ByteReader in(data, size, "fs");
    const int count = in.u16();
    if (count < 1 || count > 256)
        in.fail("palette of " + std::to_string(count) + " colours");
    const std::uint8_t* palette = in.take(static_cast<size_t>(count) * 3);
    const size_t pixelCount = static_cast<size_t>(width) * height;
    if (in.remaining() != pixelCount)
        in.fail(std::to_string(in.remaining()) + " index bytes for " + std::to_string(pixelCount) +
                " pixels");
    const std::uint8_t* indices = in.take(pixelCount);
    RgbImage image(width, height);
    std::uint8_t* out = image.pixels.data();
    for (size_t i = 0; i < pixelCount; ++i, out += 3) {
        const int index = indices[i];
        if (index >= count)
            in.fail("palette index " + std::to_string(index) + " out of range");
        out[0] = palette[index * 3];
        out[1] = palette[index * 3 + 1];
        out[2] = palette[index * 3 + 2];
    }
    return image;
}

RgbImage FsCodec::decode(const std::uint8_t* data, std::size_t size, int expectedWidth,
                         int expectedHeight) {
    checkExpectedSize(expectedWidth, expectedHeight, asPng_ ? "fs-png" : "fs");
    if (asPng_)
        return decodePngRgb(data, size, expectedWidth, expectedHeight);
    return decodePlain(data, size, expectedWidth, expectedHeight);
}

} // namespace wvc::codecs
