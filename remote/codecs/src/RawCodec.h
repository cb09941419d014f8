#pragma once
/// @file RawCodec.h
/// @brief RAW: the packed RGB8 pixels, the paper's baseline.

#include "wvc/codecs/ImageCodec.h"

namespace wvc::codecs {

/// @brief Sends the pixels as they are.
class RawCodec : public ImageCodec {
public:
    CodecId id() const override { return CodecId::Raw; }
    std::vector<std::uint8_t> encode(const RgbImage& image) override;
    RgbImage decode(const std::uint8_t* data, std::size_t size, int expectedWidth,
                    int expectedHeight) override;
};

} // namespace wvc::codecs
