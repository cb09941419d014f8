#include "NiftiHeaderCheck.h"

#include "wvc/core/Error.h"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

namespace wvc {

namespace {

/// @brief The first bytes of the file, in its own byte order.
class HeaderBytes {
public:
    HeaderBytes(std::vector<unsigned char> bytes, bool little)
        : b_(std::move(bytes)), little_(little) {}
    std::int64_t integer(std::size_t at, std::size_t size) const {
        std::uint64_t v = 0;
        for (std::size_t i = 0; i < size; ++i) { // the most significant byte first
            const std::size_t k = little_ ? at + size - 1 - i : at + i;
            v = (v << 8) | b_[k];
        }
        if (size < 8 && (v >> (8 * size - 1)) & 1) // sign-extend
            v |= ~std::uint64_t(0) << (8 * size);
        return static_cast<std::int64_t>(v);
    }
    double real(std::size_t at, std::size_t size) const {
        const std::uint64_t bits = static_cast<std::uint64_t>(integer(at, size));
        if (size == 4) {
            const std::uint32_t b32 = static_cast<std::uint32_t>(bits);
            float f;
            std::memcpy(&f, &b32, 4);
            return f;
        }
        double d;
        std::memcpy(&d, &bits, 8);
        return d;
    }
    std::string text(std::size_t at, std::size_t size) const {
        return std::string(reinterpret_cast<const char*>(b_.data() + at), size);
    }

private:
    std::vector<unsigned char> b_;
    bool little_; ///< a little-endian file
};

/// The first `n` bytes of a plain or gzip file (fewer when it is shorter).
std::vector<unsigned char> firstBytes(const std::string& path, std::size_t n) {
    std::vector<unsigned char> bytes(n);
    gzFile f = gzopen(path.c_str(), "rb");
    if (!f)
        return {};
    const int got = gzread(f, bytes.data(), static_cast<unsigned>(n));
    gzclose(f);
    bytes.resize(got > 0 ? static_cast<std::size_t>(got) : 0);
    return bytes;
}

/// NIfTI datatype -> bits per voxel, for the scalar types a CT may be stored in.
const std::map<std::int64_t, std::int64_t>& scalarTypes() {
    static const std::map<std::int64_t, std::int64_t> types{
        {2, 8},   {4, 16},   {8, 32},   {16, 32},   {64, 64},
        {256, 8}, {512, 16}, {768, 32}, {1024, 64}, {1280, 64}};
    return types;
}

} // namespace

void checkNiftiHeader(const std::string& path, const std::string& name) {
    const std::vector<unsigned char> raw = firstBytes(path, 544);
    if (raw.size() < 348)
        throw InputError("cannot read " + name + ": too short for a NIfTI header");
    std::uint32_t le = 0;
    for (int i = 3; i >= 0; --i)
        le = (le << 8) | raw[static_cast<std::size_t>(i)];
    const std::uint32_t be =
        (le >> 24) | ((le >> 8) & 0xff00) | ((le << 8) & 0xff0000) | (le << 24);
    const bool little = le == 348 || le == 540;
    const std::uint32_t size = little ? le : be;
    if (size != 348 && size != 540)
        throw InputError("cannot read " + name +
                         ": no NIfTI header (its first four bytes are not 348 or 540)");
    const bool two = size == 540;
    if (two && raw.size() < 540)
        throw InputError("cannot read " + name + ": too short for a NIfTI-2 header");
    const HeaderBytes h(raw, little);
    const std::string magic = two ? h.text(4, 4) : h.text(344, 4);
    if (magic != std::string(two ? "n+2\0" : "n+1\0", 4))
        throw InputError("cannot read " + name + ": not a single-file NIfTI image (no \"n+" +
                         std::string(two ? "2" : "1") + "\" magic)");
    const std::size_t dimAt = two ? 16 : 40, dimSize = two ? 8 : 2;
    const std::int64_t rank = h.integer(dimAt, dimSize);
    if (rank < 1 || rank > 7)
        throw InputError("cannot read " + name + ": " + std::to_string(rank) +
                         " dimensions in its NIfTI header (1 to 7 make sense)");
    for (std::int64_t d = 1; d <= rank; ++d)
        if (h.integer(dimAt + static_cast<std::size_t>(d) * dimSize, dimSize) < 1)
            throw InputError("cannot read " + name + ": an empty dimension in its NIfTI header");
    const std::int64_t type = h.integer(two ? 12 : 70, 2);
    const std::int64_t bits = h.integer(two ? 14 : 72, 2);
    const auto known = scalarTypes().find(type);
    if (known == scalarTypes().end())
        throw InputError("cannot read " + name + ": voxels of NIfTI data type " +
                         std::to_string(type) + ", not a scalar type a CT is stored in");
    if (known->second != bits)
        throw InputError("cannot read " + name +
                         ": a NIfTI data type and a bit count that disagree");
    const double offset = two ? double(h.integer(168, 8)) : h.real(108, 4);
    if (!(offset >= (two ? 544.0 : 352.0)) || offset > 1e9)
        throw InputError("cannot read " + name +
                         ": the voxel data starts inside its NIfTI header (vox_offset)");
}

} // namespace wvc
