#pragma once
/// @file FrameEncoder.h
/// @brief Private: encodes a composed frame's image with the client's codec and its
/// overlays as the vector payload. Keeps one codec object per (codec, quality); used only on
/// the render thread.

#include "wvc/codecs/ImageCodec.h"
#include "wvc/core/FrameSource.h"
#include "wvc/protocol/Messages.h"

#include <map>
#include <memory>
#include <utility>

namespace wvc {

/// @brief Fills a Frame's payloads and encode time from a ComposedFrame.
class FrameEncoder {
public:
    /// Sets meta.image, meta.vector, width, height, renderMs, composeMs, encodeMs.
    void encode(const ComposedFrame& frame, protocol::Frame& meta);

private:
    ImageCodec& codecFor(std::uint8_t codec, std::uint8_t quality);
    std::map<std::pair<std::uint8_t, std::uint8_t>, std::unique_ptr<ImageCodec>> codecs_;
};

} // namespace wvc
