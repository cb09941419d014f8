/// @file PngBuffer.cxx
/// @brief libpng in memory: full API for writing (to choose level and filters), the
/// simplified API for reading (it confines libpng's longjmp error handling internally).

#include "PngBuffer.h"

#include "wvc/core/Error.h"

#include <png.h>

#include <algorithm>
#include <cstring>
#include <string>

namespace wvc::codecs {
namespace {

void appendToVector(png_structp png, png_bytep data, png_size_t length) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + length);
}

void noFlush(png_structp) {}

/// What one PNG write needs; plain data so that longjmp out of libpng skips no destructor.
struct PngWriteJob {
    const std::uint8_t* pixels;
    int width, height, bytesPerPixel, level;
    const png_color* palette;
    int paletteSize;
    std::vector<std::uint8_t>* out;
};

/// Runs libpng; returns false when it reported an error. No C++ objects live in this frame.
bool runPngWrite(const PngWriteJob& job) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (!png)
        return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, info ? &info : nullptr);
        return false;
    }
    png_set_write_fn(png, job.out, appendToVector, noFlush);
    png_set_compression_level(png, job.level);
    const bool paletted = job.palette != nullptr;
    // Palette images compress best unfiltered; RGB renderings like the SUB/UP predictors.
    png_set_filter(png, PNG_FILTER_TYPE_BASE,
                   paletted ? PNG_FILTER_NONE : (PNG_FILTER_SUB | PNG_FILTER_UP));
    png_set_IHDR(png, info, static_cast<png_uint_32>(job.width),
                 static_cast<png_uint_32>(job.height), 8,
                 paletted ? PNG_COLOR_TYPE_PALETTE : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
    if (paletted)
        png_set_PLTE(png, info, job.palette, job.paletteSize);
    png_write_info(png, info);
    const size_t stride = static_cast<size_t>(job.width) * job.bytesPerPixel;
    for (int y = 0; y < job.height; ++y)
        png_write_row(png, job.pixels + stride * y);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

std::vector<std::uint8_t> writePng(const PngWriteJob& job) {
    job.out->reserve(static_cast<size_t>(job.width) * job.height * job.bytesPerPixel / 2 + 1024);
    if (!runPngWrite(job))
        throw Error(Error::Kind::Internal, "png: libpng failed to encode");
    return std::move(*job.out);
}

} // namespace

std::vector<std::uint8_t> encodePngRgb(const RgbImage& image, int level) {
    std::vector<std::uint8_t> out;
    const PngWriteJob job{image.pixels.data(),
                          image.width,
                          image.height,
                          3,
                          std::clamp(level, 0, 9),
                          nullptr,
                          0,
                          &out};
    return writePng(job);
}

std::vector<std::uint8_t> encodePngPalette(const std::uint8_t* indices, int width, int height,
                                           const std::vector<std::array<std::uint8_t, 3>>& palette,
                                           int level) {
    png_color colors[256];
    const int count = static_cast<int>(std::min<size_t>(palette.size(), 256));
    for (int i = 0; i < count; ++i)
        colors[i] = png_color{palette[i][0], palette[i][1], palette[i][2]};
    std::vector<std::uint8_t> out;
    const PngWriteJob job{indices, width, height, 1, std::clamp(level, 0, 9), colors, count, &out};
    return writePng(job);
}

bool readPngSize(const std::uint8_t* data, std::size_t size, int& width, int& height) {
    // Signature (8), IHDR length (4) and type (4), width (4), height (4).
    static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size < 24 || std::memcmp(data, kSignature, 8) != 0 || std::memcmp(data + 12, "IHDR", 4))
        return false;
    auto be32 = [&](size_t at) {
        return (std::uint32_t(data[at]) << 24) | (std::uint32_t(data[at + 1]) << 16) |
               (std::uint32_t(data[at + 2]) << 8) | std::uint32_t(data[at + 3]);
    };
    const std::uint32_t w = be32(16), h = be32(20);
    if (w == 0 || h == 0 || w > 0x7fffffffu || h > 0x7fffffffu)
        return false;
    width = static_cast<int>(w);
    height = static_cast<int>(h);
    return true;
}

RgbImage decodePngRgb(const std::uint8_t* data, std::size_t size, int expectedWidth,
                      int expectedHeight, bool requireExactEnd) {
    int w = 0, h = 0;
    if (!readPngSize(data, size, w, h))
        throw ProtocolError("png: not a PNG payload");
    // Empty IEND chunk: length 0, type, CRC.
    static const std::uint8_t kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
    if (requireExactEnd && (size < 24 + 12 || std::memcmp(data + size - 12, kIend, 12) != 0))
        throw ProtocolError("png: payload does not end with the IEND chunk (truncated?)");
    if (w != expectedWidth || h != expectedHeight)
        throw ProtocolError("png: payload is " + std::to_string(w) + "x" + std::to_string(h) +
                            ", expected " + std::to_string(expectedWidth) + "x" +
                            std::to_string(expectedHeight));
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&image, data, size))
        throw ProtocolError(std::string("png: bad header (") + image.message + ")");
    if (static_cast<int>(image.width) != expectedWidth ||
        static_cast<int>(image.height) != expectedHeight) {
        png_image_free(&image);
        throw ProtocolError("png: header size does not match the payload");
    }
    image.format = PNG_FORMAT_RGB;
    RgbImage out(expectedWidth, expectedHeight);
    if (!png_image_finish_read(&image, nullptr, out.pixels.data(), 0, nullptr)) {
        const std::string why = image.message;
        png_image_free(&image);
        throw ProtocolError("png: corrupt payload (" + why + ")");
    }
    return out;
}

} // namespace wvc::codecs
