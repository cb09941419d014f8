#include "WallBand.h"

#include <algorithm>
#include <thread>

namespace wvc {

namespace {

/// One sheet: positions p = 0..n-1 along the axis, each a run of w voxels at base + p * step.
/// out = voxels with a set voxel of `in` at most `width` positions away along the axis.
void dilateSheet(const std::uint8_t* in, std::uint8_t* out, int n, size_t step, int w, int width,
                 std::vector<int>& seen) {
    seen.assign(size_t(w), -(1 << 29));
    for (int p = 0; p < n; ++p) {
        const std::uint8_t* src = in + size_t(p) * step;
        std::uint8_t* dst = out + size_t(p) * step;
        for (int i = 0; i < w; ++i) {
            if (src[i])
                seen[size_t(i)] = p;
            dst[i] = std::uint8_t(p - seen[size_t(i)] <= width);
        }
    }
    seen.assign(size_t(w), 1 << 29);
    for (int p = n - 1; p >= 0; --p) {
        const std::uint8_t* src = in + size_t(p) * step;
        std::uint8_t* dst = out + size_t(p) * step;
        for (int i = 0; i < w; ++i) {
            if (src[i])
                seen[size_t(i)] = p;
            dst[i] = std::uint8_t(dst[i] | (seen[size_t(i)] - p <= width));
        }
    }
}

template <class Fn> void parallelFor(int count, Fn fn) {
    const int threads = std::clamp(int(std::thread::hardware_concurrency()), 1, 16);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            std::vector<int> seen;
            for (int item = t; item < count; item += threads)
                fn(item, seen);
        });
    for (auto& thread : pool)
        thread.join();
}

} // namespace

std::vector<std::uint8_t> WallBand::compute(const std::uint8_t* distance,
                                            const std::array<int, 3>& dims, int width) {
    const int nx = dims[0], ny = dims[1], nz = dims[2];
    const size_t nxy = size_t(nx) * size_t(ny), count = nxy * size_t(nz);
    std::vector<std::uint8_t> a(count), b(count);
    for (size_t v = 0; v < count; ++v)
        a[v] = distance[v] >= 1;
    parallelFor(ny * nz, [&](int row, std::vector<int>& seen) {
        dilateSheet(a.data() + size_t(row) * nx, b.data() + size_t(row) * nx, nx, 1, 1, width,
                    seen);
    });
    parallelFor(nz, [&](int k, std::vector<int>& seen) {
        dilateSheet(b.data() + size_t(k) * nxy, a.data() + size_t(k) * nxy, ny, size_t(nx), nx,
                    width, seen);
    });
    parallelFor(ny, [&](int j, std::vector<int>& seen) {
        dilateSheet(a.data() + size_t(j) * nx, b.data() + size_t(j) * nx, nz, nxy, nx, width, seen);
    });
    for (size_t v = 0; v < count; ++v)
        b[v] = std::uint8_t(b[v] && distance[v] <= width);
    return b;
}

} // namespace wvc
