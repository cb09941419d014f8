#pragma once
/// @file ZlibCodec.h
/// @brief ZLIB: deflate of the packed RGB8 pixels.

#include "wvc/codecs/ImageCodec.h"

namespace wvc::codecs {

/// @brief Lossless deflate of the raw pixels at a chosen level.
class ZlibCodec : public ImageCodec {
public:
    explicit ZlibCodec(int level) : level_(level) {}
    CodecId id() const override { return CodecId::Zlib; }
    std::vector<std::uint8_t> encode(const RgbImage& image) override;
    RgbImage decode(const std::uint8_t* data, std::size_t size, int expectedWidth,
                    int expectedHeight) override;

private:
    int level_;
};

} // namespace wvc::codecs
