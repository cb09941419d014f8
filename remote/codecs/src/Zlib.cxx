/// @file Zlib.cxx
/// @brief zlib compression with a bounded inflate.

#include "wvc/codecs/Zlib.h"

#include "wvc/core/Error.h"

#include <zlib.h>

#include <algorithm>
#include <limits>
#include <string>

namespace wvc {

std::vector<std::uint8_t> zlibCompress(const std::uint8_t* data, std::size_t size, int level) {
    level = std::clamp(level, 0, 9);
    if (size > std::numeric_limits<uLong>::max() / 2)
        throw InputError("zlib: buffer too large");
    uLongf bound = compressBound(static_cast<uLong>(size));
    std::vector<std::uint8_t> out(bound);
    const int rc = compress2(out.data(), &bound, data, static_cast<uLong>(size), level);
    if (rc != Z_OK)
        throw Error(Error::Kind::Internal, "zlib: compress2 failed (" + std::to_string(rc) + ")");
    out.resize(bound);
    return out;
}

namespace {

/// @brief Owns a z_stream set up for inflating; ends it on destruction.
class Inflater {
public:
    Inflater() {
        if (inflateInit(&stream_) != Z_OK)
            throw Error(Error::Kind::Internal, "zlib: inflateInit failed");
    }
    ~Inflater() { inflateEnd(&stream_); }
    Inflater(const Inflater&) = delete;
    Inflater& operator=(const Inflater&) = delete;
    z_stream& stream() { return stream_; }

private:
    z_stream stream_{};
};

} // namespace

std::vector<std::uint8_t> zlibDecompress(const std::uint8_t* data, std::size_t size,
                                         std::size_t maxOutput) {
    if (size > std::numeric_limits<uInt>::max() || maxOutput > std::numeric_limits<uInt>::max())
        throw ProtocolError("zlib: payload too large");
    // Grow the output as inflating needs it, never past maxOutput + 1 (the extra byte tells a
    // stream that fits exactly from one that would go on).
    const std::size_t hardCap = maxOutput + 1;
    std::vector<std::uint8_t> out(std::min(hardCap, std::max<std::size_t>(65536, size * 4)));
    Inflater inflater;
    z_stream& z = inflater.stream();
    z.next_in = const_cast<Bytef*>(data);
    z.avail_in = static_cast<uInt>(size);
    int rc = Z_OK;
    while (true) {
        z.next_out = out.data() + z.total_out;
        z.avail_out = static_cast<uInt>(out.size() - z.total_out);
        rc = inflate(&z, Z_FINISH);
        if (z.total_out > maxOutput)
            throw ProtocolError("zlib: inflated data exceeds the limit of " +
                                std::to_string(maxOutput) + " bytes");
        if (rc == Z_STREAM_END || z.avail_out != 0 || (rc != Z_OK && rc != Z_BUF_ERROR))
            break;
        out.resize(std::min(hardCap, out.size() * 2));
    }
    if (rc != Z_STREAM_END)
        throw ProtocolError(std::string("zlib: corrupt or truncated stream") +
                            (z.msg ? std::string(" (") + z.msg + ")" : std::string()));
    if (z.avail_in != 0)
        throw ProtocolError("zlib: trailing bytes after the stream");
    out.resize(z.total_out);
    return out;
}

} // namespace wvc
