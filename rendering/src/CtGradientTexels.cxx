#include "CtGradientTexels.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace wvc {

namespace {

std::uint32_t packLevel(int difference) {
    const int level = static_cast<int>(std::lround(difference / CtGradientTexels::kUnitHu));
    const int clamped =
        std::clamp(level, -CtGradientTexels::kMaxLevel, CtGradientTexels::kMaxLevel);
    return static_cast<std::uint32_t>(clamped + CtGradientTexels::kZeroLevel);
}

/// One z-slice of the packed differences.
void computeSlice(const unsigned short* ct, const int dims[3], int k, std::uint32_t* out) {
    const size_t nx = size_t(dims[0]), nxy = nx * size_t(dims[1]);
    const size_t below = k > 0 ? nxy : 0, above = k + 1 < dims[2] ? nxy : 0;
    const unsigned short* slice = ct + size_t(k) * nxy;
    for (int j = 0; j < dims[1]; ++j) {
        const size_t back = j > 0 ? nx : 0, front = j + 1 < dims[1] ? nx : 0;
        const unsigned short* row = slice + size_t(j) * nx;
        std::uint32_t* dst = out + size_t(k) * nxy + size_t(j) * nx;
        for (int i = 0; i < dims[0]; ++i) {
            const unsigned short* v = row + i;
            const int dx = int(v[i + 1 < dims[0] ? 1 : 0]) - int(v[i > 0 ? -1 : 0]);
            const int dy = int(*(v + front)) - int(*(v - back));
            const int dz = int(*(v + above)) - int(*(v - below));
            dst[i] = packLevel(dx) | (packLevel(dy) << 10) | (packLevel(dz) << 20) | (3u << 30);
        }
    }
}

} // namespace

std::vector<std::uint32_t> CtGradientTexels::compute(const std::vector<unsigned short>& texels,
                                                     const int dims[3]) {
    std::vector<std::uint32_t> packed(texels.size());
    if (texels.size() != size_t(dims[0]) * size_t(dims[1]) * size_t(dims[2]) || packed.empty())
        return packed;
    const int threads = int(std::clamp(std::thread::hardware_concurrency(), 1u, 16u));
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int k = t; k < dims[2]; k += threads)
                computeSlice(texels.data(), dims, k, packed.data());
        });
    for (auto& thread : pool)
        thread.join();
    return packed;
}

} // namespace wvc
