/// @file PngFile.cxx
#include "wvc/codecs/PngFile.h"

#include "PngBuffer.h"
#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"

#include <png.h>

#include <cstring>
#include <fstream>
#include <iterator>

namespace wvc {
namespace {
constexpr int kMaxFileSide = 16384;
constexpr std::streamoff kMaxFileBytes = 512ll << 20;

std::vector<std::uint8_t> readWholeFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in)
        throw IoError("cannot open " + path);
    const std::streamoff size = in.tellg();
    if (size < 0 || size > kMaxFileBytes)
        throw InputError(path + ": file too large for a PNG");
    std::vector<std::uint8_t> bytes(static_cast<size_t>(size));
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), size))
        throw IoError("cannot read " + path);
    return bytes;
}
} // namespace

RgbImage readPngFile(const std::string& path) {
    const std::vector<std::uint8_t> bytes = readWholeFile(path);
    int w = 0, h = 0;
    if (!codecs::readPngSize(bytes.data(), bytes.size(), w, h))
        throw InputError(path + ": not a PNG file");
    if (w > kMaxFileSide || h > kMaxFileSide)
        throw InputError(path + ": PNG of " + std::to_string(w) + "x" + std::to_string(h) +
                         " is too large");
    try {
        return codecs::decodePngRgb(bytes.data(), bytes.size(), w, h, false);
    } catch (const ProtocolError& e) {
        throw InputError(path + ": " + e.what());
    }
}

void writePngFile(const std::string& path, const RgbImage& image) {
    if (image.empty() || image.pixels.size() != static_cast<size_t>(image.width) * image.height * 3)
        throw InputError("cannot write an empty or inconsistent image to " + path);
    writeFileAtomically(path, codecs::encodePngRgb(image, 6));
}

} // namespace wvc
