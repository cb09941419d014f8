#pragma once
/// @file PngCodec.h
/// @brief PNG: 24-bit RGB PNG (libpng).

#include "wvc/codecs/ImageCodec.h"

namespace wvc::codecs {

/// @brief Lossless PNG with the SUB/UP filters at a chosen zlib level.
class PngCodec : public ImageCodec {
public:
    explicit PngCodec(int level) : level_(level) {}
    CodecId id() const override { return CodecId::Png; }
    std::vector<std::uint8_t> encode(const RgbImage& image) override;
    RgbImage decode(const std::uint8_t* data, std::size_t size, int expectedWidth,
                    int expectedHeight) override;

private:
    int level_;
};

} // namespace wvc::codecs
