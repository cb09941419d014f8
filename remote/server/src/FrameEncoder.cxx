#include "FrameEncoder.h"

#include "wvc/codecs/OverlayCodec.h"
#include "wvc/core/Error.h"

#include <chrono>

namespace wvc {

ImageCodec& FrameEncoder::codecFor(std::uint8_t codec, std::uint8_t quality) {
    const std::optional<CodecId> id = codecIdFromWire(codec);
    if (!id)
        throw ProtocolError("server: unknown codec " + std::to_string(codec));
    // Quality matters to JPEG only; other codecs share one object.
    const std::uint8_t key = *id == CodecId::Jpeg ? quality : 0;
    auto& slot = codecs_[{codec, key}];
    if (!slot) {
        CodecParams params;
        params.jpegQuality = quality;
        slot = makeCodec(*id, params);
    }
    return *slot;
}

void FrameEncoder::encode(const ComposedFrame& frame, protocol::Frame& meta) {
    const auto start = std::chrono::steady_clock::now();
    meta.image = codecFor(meta.codec, meta.quality).encode(frame.image);
    meta.vector = encodeOverlays(frame.overlays);
    const auto end = std::chrono::steady_clock::now();
    meta.width = static_cast<std::uint16_t>(frame.image.width);
    meta.height = static_cast<std::uint16_t>(frame.image.height);
    meta.renderMs = static_cast<float>(frame.renderMs);
    meta.composeMs = static_cast<float>(frame.composeMs);
    meta.encodeMs = std::chrono::duration<float, std::milli>(end - start).count();
}

} // namespace wvc
