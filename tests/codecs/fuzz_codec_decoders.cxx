/// @file fuzz_codec_decoders.cxx
/// @brief libFuzzer target for the eight image decoders and the overlay decoder: whatever the
/// bytes, a decoder either throws wvc::ProtocolError or returns an image of exactly the
/// expected size. Byte 0 picks the decoder (0..7 codecs, 8 overlays), byte 1 the frame size.

#include "wvc/codecs/ImageCodec.h"
#include "wvc/codecs/OverlayCodec.h"
#include "wvc/core/Error.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>

namespace {
constexpr int kSizes[][2] = {{1, 1}, {8, 8}, {13, 7}, {64, 48}};
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 2)
        return 0;
    const int which = data[0] % (wvc::kCodecCount + 1);
    const int* wh = kSizes[data[1] % 4];
    data += 2;
    size -= 2;
    try {
        if (which == wvc::kCodecCount) {
            wvc::decodeOverlays(data, size);
            return 0;
        }
        // One object per codec for the whole run, as a client keeps them.
        static std::unique_ptr<wvc::ImageCodec> codecs[wvc::kCodecCount];
        auto& codec = codecs[which];
        if (!codec)
            codec = wvc::makeCodec(static_cast<wvc::CodecId>(which));
        const wvc::RgbImage image = codec->decode(data, size, wh[0], wh[1]);
        if (image.width != wh[0] || image.height != wh[1] ||
            image.pixels.size() != static_cast<std::size_t>(wh[0]) * wh[1] * 3)
            std::abort();
    } catch (const wvc::ProtocolError&) {
    }
    return 0;
}
