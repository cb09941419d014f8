#pragma once
/// @file ByteWriter.h
/// @brief Private: appends little-endian fields to a byte vector.

#include "wvc/core/Error.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace wvc::protocol {

/// @brief Little-endian writer over a growing byte vector.
class ByteWriter {
public:
    explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}

    void u8(std::uint8_t v) { out_.push_back(v); }
    void i8(std::int8_t v) { u8(static_cast<std::uint8_t>(v)); }
    void u16(std::uint16_t v) {
        u8(static_cast<std::uint8_t>(v & 0xff));
        u8(static_cast<std::uint8_t>(v >> 8));
    }
    void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
    void u32(std::uint32_t v) {
        for (int shift = 0; shift < 32; shift += 8)
            u8(static_cast<std::uint8_t>((v >> shift) & 0xff));
    }
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void f32(float v) {
        std::uint32_t bits = 0;
        std::memcpy(&bits, &v, sizeof bits);
        u32(bits);
    }
    void bytes(const std::uint8_t* data, std::size_t size) {
        out_.insert(out_.end(), data, data + size);
    }
    /// u16 length + bytes; throws ProtocolError above `limit`.
    void string(const std::string& s, std::size_t limit) {
        if (s.size() > limit)
            throw ProtocolError("protocol: string of " + std::to_string(s.size()) +
                                " bytes exceeds the limit of " + std::to_string(limit));
        u16(static_cast<std::uint16_t>(s.size()));
        bytes(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
    }
    /// u32 length + bytes; throws ProtocolError above `limit`.
    void blob(const std::vector<std::uint8_t>& b, std::size_t limit) {
        if (b.size() > limit)
            throw ProtocolError("protocol: payload of " + std::to_string(b.size()) +
                                " bytes exceeds the limit of " + std::to_string(limit));
        u32(static_cast<std::uint32_t>(b.size()));
        bytes(b.data(), b.size());
    }

private:
    std::vector<std::uint8_t>& out_;
};

} // namespace wvc::protocol
