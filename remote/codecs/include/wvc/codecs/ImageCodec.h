#pragma once
/// @file ImageCodec.h
/// @brief One interface for the eight image codecs (paper section 7).
///
/// Payload formats (all integers little endian). The frame message carries the codec and the
/// frame size, so payloads hold only what the decoder cannot know:
/// - raw:      width*height*3 bytes, RGB rows top to bottom.
/// - zlib:     a zlib stream whose inflated content is exactly the raw payload.
/// - png:      a PNG file; any colour type is accepted on decode, the size must match.
/// - jpeg:     a JFIF file from TurboJPEG; the size must match.
/// - fs:       u16 palette count n (1..256), n*3 bytes RGB palette, width*height bytes of
///             palette indices (each < n). The palette is adaptive (median cut, see
///             MedianCutPalette) and is sent with every frame.
/// - fs-png:   the same indices and palette as an 8-bit palette PNG.
/// - ccc:      u8 colour mode, then a palette + 4 bytes per 4x4 cell (2 bits per pixel) or
///             6 bytes per cell (RGB565 colours); details in remote/codecs/src/CccCodec.h.
/// - ccc-zlib: a zlib stream whose inflated content is exactly a ccc payload.
///
/// Decoders are fed bytes from the network: they validate every length, count and size, never
/// allocate more than the expected image (plus a small header) and throw ProtocolError on any
/// bad payload.

#include "wvc/codecs/CodecId.h"
#include <cstddef> // before RgbImage.h, which uses size_t without it

#include "wvc/core/RgbImage.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace wvc {

/// Largest frame side a decoder accepts (bounds every allocation a payload can cause).
constexpr int kMaxCodecImageSide = 4096;

/// @brief Encodes RGB images into a payload and decodes payloads back. An object keeps its
/// working buffers and library handles between calls, so reuse one per thread; objects are
/// not thread safe.
class ImageCodec {
public:
    virtual ~ImageCodec() = default;
    virtual CodecId id() const = 0;
    /// Encodes `image` (non-empty, sides <= kMaxCodecImageSide). Throws InputError on a bad
    /// image.
    virtual std::vector<std::uint8_t> encode(const RgbImage& image) = 0;
    /// Decodes a payload that must describe an image of exactly expectedWidth x
    /// expectedHeight. Throws ProtocolError on anything wrong with the bytes or the sizes.
    virtual RgbImage decode(const std::uint8_t* data, std::size_t size, int expectedWidth,
                            int expectedHeight) = 0;
    RgbImage decode(const std::vector<std::uint8_t>& payload, int expectedWidth,
                    int expectedHeight) {
        return decode(payload.data(), payload.size(), expectedWidth, expectedHeight);
    }
};

/// A new codec object; `params` are clamped to their valid ranges.
std::unique_ptr<ImageCodec> makeCodec(CodecId id, const CodecParams& params = {});

} // namespace wvc
