#pragma once
/// @file ByteWriter.h
/// @brief Appends little-endian integers and varints to a byte vector (private to codecs).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wvc::codecs {

/// @brief Little-endian and LEB128 writer over a growing byte vector.
class ByteWriter {
public:
    explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
    void u8(std::uint8_t v) { out_.push_back(v); }
    void u16(std::uint16_t v) {
        out_.push_back(static_cast<std::uint8_t>(v & 0xff));
        out_.push_back(static_cast<std::uint8_t>(v >> 8));
    }
    void bytes(const std::uint8_t* p, std::size_t n) { out_.insert(out_.end(), p, p + n); }
    /// Unsigned LEB128.
    void varint(std::uint64_t v) {
        while (v >= 0x80) {
            out_.push_back(static_cast<std::uint8_t>(v | 0x80));
            v >>= 7;
        }
        out_.push_back(static_cast<std::uint8_t>(v));
    }
    /// Zigzag then LEB128.
    void svarint(std::int64_t v) {
        varint((static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63));
    }

private:
    std::vector<std::uint8_t>& out_;
};

} // namespace wvc::codecs
