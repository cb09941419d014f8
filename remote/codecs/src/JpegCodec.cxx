/// @file JpegCodec.cxx
#include "JpegCodec.h"

#include "CodecChecks.h"

#include <turbojpeg.h>

#include <algorithm>
#include <limits>

namespace wvc::codecs {
namespace {
int toTjSubsampling(JpegSubsampling s) {
    switch (s) {
    case JpegSubsampling::S444:
        return TJSAMP_444;
    case JpegSubsampling::S422:
        return TJSAMP_422;
    case JpegSubsampling::S420:
        break;
    }
    return TJSAMP_420;
}

std::string tjMessage(tjhandle handle) {
    const char* m = tjGetErrorStr2(handle);
    return m ? m : "unknown TurboJPEG error";
}
} // namespace

JpegCodec::JpegCodec(int quality, JpegSubsampling subsampling)
    : quality_(std::clamp(quality, 1, 100)), tjSubsampling_(toTjSubsampling(subsampling)) {}

JpegCodec::~JpegCodec() {
    if (compressor_)
        tjDestroy(static_cast<tjhandle>(compressor_));
    if (decompressor_)
        tjDestroy(static_cast<tjhandle>(decompressor_));
}

std::vector<std::uint8_t> JpegCodec::encode(const RgbImage& image) {
    checkEncodable(image, "jpeg");
    if (!compressor_ && !(compressor_ = tjInitCompress()))
        throw Error(Error::Kind::Internal, "jpeg: cannot create a TurboJPEG compressor");
    auto* handle = static_cast<tjhandle>(compressor_);
    const unsigned long bound = tjBufSize(image.width, image.height, tjSubsampling_);
    if (buffer_.size() < bound)
        buffer_.resize(bound);
    unsigned char* out = buffer_.data();
    unsigned long outSize = bound;
    if (tjCompress2(handle, image.pixels.data(), image.width, 0, image.height, TJPF_RGB, &out,
                    &outSize, tjSubsampling_, quality_, TJFLAG_NOREALLOC) != 0)
        throw Error(Error::Kind::Internal, "jpeg: " + tjMessage(handle));
    return std::vector<std::uint8_t>(buffer_.begin(), buffer_.begin() + outSize);
}

RgbImage JpegCodec::decode(const std::uint8_t* data, std::size_t size, int expectedWidth,
                           int expectedHeight) {
    checkExpectedSize(expectedWidth, expectedHeight, "jpeg");
    if (size < 4 || size > std::numeric_limits<unsigned int>::max())
        throw ProtocolError("jpeg: payload of " + std::to_string(size) + " bytes");
    if (!decompressor_ && !(decompressor_ = tjInitDecompress()))
        throw Error(Error::Kind::Internal, "jpeg: cannot create a TurboJPEG decompressor");
    auto* handle = static_cast<tjhandle>(decompressor_);
    int width = 0, height = 0, subsampling = 0, colorspace = 0;
    if (tjDecompressHeader3(handle, data, static_cast<unsigned long>(size), &width, &height,
                            &subsampling, &colorspace) != 0)
        throw ProtocolError("jpeg: bad header (" + tjMessage(handle) + ")");
    if (width != expectedWidth || height != expectedHeight)
        throw ProtocolError("jpeg: payload is " + std::to_string(width) + "x" +
                            std::to_string(height) + ", expected " + std::to_string(expectedWidth) +
                            "x" + std::to_string(expectedHeight));
    RgbImage image(width, height);
    if (tjDecompress2(handle, data, static_cast<unsigned long>(size), image.pixels.data(), width, 0,
                      height, TJPF_RGB, TJFLAG_STOPONWARNING | TJFLAG_LIMITSCANS) != 0)
        throw ProtocolError("jpeg: corrupt payload (" + tjMessage(handle) + ")");
    return image;
}

} // namespace wvc::codecs
