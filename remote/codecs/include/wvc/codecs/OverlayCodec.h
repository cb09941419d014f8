#pragma once
/// @file OverlayCodec.h
/// @brief The vector payload of a frame: the overlay list in a compact binary form, then
/// zlib-compressed (paper section 3).
///
/// Body before compression (integers little endian, "varint" = unsigned LEB128, "svarint" =
/// zigzag-encoded signed varint):
///   u8 format version (1)
///   varint polyline count, then per polyline:
///     4 x u8 colour RGBA, varint width in 1/8 px, 4 x svarint clip x, y, width, height,
///     varint point count, first point as 2 x svarint in 1/8 px, each further point as
///     2 x svarint deltas in 1/8 px from the previous one
///   varint marker count, then per marker:
///     u8 shape, 4 x u8 colour, 4 x svarint clip, 2 x svarint x, y in 1/8 px,
///     varint size in 1/8 px
///
/// Quantization: coordinates, line widths and marker sizes are rounded to the nearest 1/8
/// frame pixel (error <= 1/16 px); values already on that grid round-trip exactly.
/// Coordinates are clamped to +-kOverlayMaxCoordinate px, widths and sizes to
/// [0, kOverlayMaxExtent] px; clip rectangles are integers and exact. Colours and shapes are
/// exact. Encoding throws InputError on non-finite numbers.
///
/// Limits on decode (ProtocolError when exceeded): kOverlayMaxItems polylines and as many
/// markers, kOverlayMaxPoints points in all, kOverlayMaxBodyBytes inflated bytes; trailing
/// bytes, unknown versions or shapes and truncated data are errors too.

#include "wvc/core/Overlay.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wvc {

constexpr float kOverlayMaxCoordinate = 1048576.0f; ///< 2^20 px
constexpr float kOverlayMaxExtent = 4096.0f;        ///< line width / marker size, px
constexpr std::size_t kOverlayMaxItems = 4096;
constexpr std::size_t kOverlayMaxPoints = 262144;
constexpr std::size_t kOverlayMaxBodyBytes = 4u << 20;

/// Encodes an overlay list as the vector payload (zlib at level 6: payloads are small).
std::vector<std::uint8_t> encodeOverlays(const OverlayList& overlays);
/// Decodes a vector payload. Throws ProtocolError on bad or oversized data.
OverlayList decodeOverlays(const std::uint8_t* data, std::size_t size);
inline OverlayList decodeOverlays(const std::vector<std::uint8_t>& payload) {
    return decodeOverlays(payload.data(), payload.size());
}

} // namespace wvc
