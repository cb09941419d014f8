#pragma once
/// @file Zlib.h
/// @brief zlib-format compression of byte buffers, with a hard limit on what inflating may
/// produce (so a small hostile payload cannot expand into gigabytes).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wvc {

/// Deflates `size` bytes at `level` (0..9, clamped) into a zlib stream.
std::vector<std::uint8_t> zlibCompress(const std::uint8_t* data, std::size_t size, int level);
/// Inflates one complete zlib stream that must produce at most `maxOutput` bytes and end
/// exactly at the end of the input. Throws ProtocolError on corrupt or truncated data,
/// trailing bytes, or output beyond `maxOutput`; never allocates more than `maxOutput`.
std::vector<std::uint8_t> zlibDecompress(const std::uint8_t* data, std::size_t size,
                                         std::size_t maxOutput);

} // namespace wvc
