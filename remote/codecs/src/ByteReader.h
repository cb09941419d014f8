#pragma once
/// @file ByteReader.h
/// @brief Bounds-checked reading of little-endian integers and varints from untrusted bytes
/// (private to codecs). Every read past the end throws ProtocolError.

#include "wvc/core/Error.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace wvc::codecs {

/// @brief Cursor over a byte range that throws ProtocolError instead of reading past it.
class ByteReader {
public:
    ByteReader(const std::uint8_t* data, std::size_t size, const char* what)
        : p_(data), end_(data + size), what_(what) {}
    std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
    bool atEnd() const { return p_ == end_; }
    std::uint8_t u8() {
        need(1);
        return *p_++;
    }
    std::uint16_t u16() {
        need(2);
        const std::uint16_t v = static_cast<std::uint16_t>(p_[0] | (p_[1] << 8));
        p_ += 2;
        return v;
    }
    /// Returns a pointer to the next `n` bytes and skips them.
    const std::uint8_t* take(std::size_t n) {
        need(n);
        const std::uint8_t* at = p_;
        p_ += n;
        return at;
    }
    /// Unsigned LEB128 of at most 10 bytes that fits 64 bits.
    std::uint64_t varint() {
        std::uint64_t v = 0;
        for (int shift = 0; shift < 64; shift += 7) {
            const std::uint8_t b = u8();
            if (shift == 63 && (b & 0x7e))
                fail("varint overflows 64 bits");
            v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
            if (!(b & 0x80))
                return v;
        }
        fail("varint too long");
    }
    std::int64_t svarint() {
        const std::uint64_t z = varint();
        return static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
    }
    /// Throws ProtocolError unless every byte was consumed.
    void expectEnd() const {
        if (!atEnd())
            fail(std::to_string(remaining()) + " trailing bytes");
    }
    [[noreturn]] void fail(const std::string& why) const {
        throw ProtocolError(std::string(what_) + ": " + why);
    }

private:
    void need(std::size_t n) const {
        if (remaining() < n)
            fail("truncated");
    }
    const std::uint8_t* p_;
    const std::uint8_t* end_;
    const char* what_;
};

} // namespace wvc::codecs
