#pragma once
/// @file ByteReader.h
/// @brief Private: reads little-endian fields from a payload, failing with a typed error.

#include "wvc/protocol/MessageParser.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace wvc::protocol {

/// @brief Thrown inside the parser only; feed() turns it into a ParseError.
struct DecodeFailure {
    ParseErrorCode code;
    std::string detail;
};

/// @brief Bounds-checked little-endian reader over one payload.
class ByteReader {
public:
    ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    std::uint8_t u8() {
        need(1);
        return data_[pos_++];
    }
    std::int8_t i8() { return static_cast<std::int8_t>(u8()); }
    std::uint16_t u16() {
        need(2);
        const std::uint16_t v = static_cast<std::uint16_t>(data_[pos_] | (data_[pos_ + 1] << 8));
        pos_ += 2;
        return v;
    }
    std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
    std::uint32_t u32() {
        need(4);
        std::uint32_t v = 0;
        for (int i = 3; i >= 0; --i)
            v = (v << 8) | data_[pos_ + static_cast<std::size_t>(i)];
        pos_ += 4;
        return v;
    }
    std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
    float f32() {
        const std::uint32_t bits = u32();
        float v = 0.0f;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    }
    void bytes(std::uint8_t* out, std::size_t size) {
        need(size);
        std::memcpy(out, data_ + pos_, size);
        pos_ += size;
    }
    std::string string(std::size_t limit, const char* what) {
        const std::size_t size = u16();
        if (size > limit)
            throw DecodeFailure{ParseErrorCode::BadField,
                                std::string(what) + " longer than " + std::to_string(limit)};
        need(size);
        std::string s(reinterpret_cast<const char*>(data_ + pos_), size);
        pos_ += size;
        return s;
    }
    std::vector<std::uint8_t> blob(std::size_t limit, const char* what) {
        const std::size_t size = u32();
        if (size > limit)
            throw DecodeFailure{ParseErrorCode::BadField,
                                std::string(what) + " longer than " + std::to_string(limit)};
        need(size);
        std::vector<std::uint8_t> b(data_ + pos_, data_ + pos_ + size);
        pos_ += size;
        return b;
    }
    /// Fails with TrailingBytes unless the payload was consumed exactly.
    void finish() const {
        if (pos_ != size_)
            throw DecodeFailure{ParseErrorCode::TrailingBytes,
                                std::to_string(size_ - pos_) + " bytes after the last field"};
    }

    /// Bytes not read yet (optional trailing fields).
    std::size_t remaining() const { return size_ - pos_; }

private:
    void need(std::size_t n) const {
        if (n > size_ - pos_)
            throw DecodeFailure{ParseErrorCode::Truncated, "payload ends inside a field"};
    }
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

} // namespace wvc::protocol
