#pragma once
/// @file FsCodec.h
/// @brief FS and FS+PNG: Floyd-Steinberg dithering to an adaptive 8-bit palette.

#include "FloydSteinbergDither.h"
#include "MedianCutPalette.h"
#include "wvc/codecs/ImageCodec.h"

namespace wvc::codecs {

/// @brief Builds a median-cut palette of up to 256 colours from each frame, dithers the frame
/// onto it and sends palette + indices: as a plain payload (fs: u16 count, count*3 RGB,
/// width*height indices) or as an 8-bit palette PNG (fs-png).
class FsCodec : public ImageCodec {
public:
    FsCodec(bool asPng, int zlibLevel) : asPng_(asPng), level_(zlibLevel) {}
    CodecId id() const override { return asPng_ ? CodecId::FsPng : CodecId::Fs; }
    std::vector<std::uint8_t> encode(const RgbImage& image) override;
    RgbImage decode(const std::uint8_t* data, std::size_t size, int expectedWidth,
                    int expectedHeight) override;

private:
    RgbImage decodePlain(const std::uint8_t* data, std::size_t size, int width, int height) const;
    bool asPng_;
    int level_;
    MedianCutPalette histogram_;
    FloydSteinbergDither dither_;
    std::vector<std::uint8_t> indices_;
};

} // namespace wvc::codecs
