#pragma once
/// @file DecodedFrame.h
/// @brief A frame from the server after decoding: the image, its overlays and the frame's
/// metadata (payloads dropped), ready to be shown.

#include <cstddef> // before RgbImage.h, which uses size_t without it

#include "wvc/core/Overlay.h"
#include "wvc/core/RgbImage.h"
#include "wvc/protocol/Messages.h"

#include <QMetaType>

#include <memory>
#include <string>

namespace wvc {

/// @brief One decoded frame. `info` is the Frame message with `image` and `vector` emptied.
struct DecodedFrame {
    protocol::Frame info;
    RgbImage image;
    OverlayList overlays;
    std::size_t imageBytes = 0;  ///< size of the image payload as received
    std::size_t vectorBytes = 0; ///< size of the vector payload as received
    double decodeMs = 0.0;       ///< image + overlay decoding on the decode thread
    std::string error;           ///< non-empty: the payload could not be decoded
};
using DecodedFramePtr = std::shared_ptr<const DecodedFrame>;

} // namespace wvc

Q_DECLARE_METATYPE(wvc::DecodedFramePtr)
