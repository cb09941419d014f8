/// @file LumenVolumeOps.cxx
/// @brief Threaded separable voxel loops used by LumenSegmenter.

#include "LumenVolumeOps.h"

#include <algorithm>
#include <thread>

namespace wvc {

void LumenVolumeOps::parallelFor(int count, int threads, const std::function<void(int, int)>& fn) {
    threads = std::max(1, std::min(threads, count));
    if (threads == 1) {
        fn(0, count);
        return;
    }
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
        const int b = int(std::int64_t(count) * t / threads);
        const int e = int(std::int64_t(count) * (t + 1) / threads);
        pool.emplace_back([&fn, b, e] { fn(b, e); });
    }
    for (auto& th : pool)
        th.join();
}

namespace {

/// Smooths one line of n samples with stride `stride` in place using `tmp` (size n).
void smoothLine(std::int16_t* p, std::size_t stride, int n, std::vector<int>& tmp) {
    if (n < 2)
        return;
    for (int x = 0; x < n; ++x)
        tmp[x] = p[x * stride];
    for (int x = 0; x < n; ++x) {
        const int a = tmp[x > 0 ? x - 1 : 0];
        const int c = tmp[x + 1 < n ? x + 1 : n - 1];
        p[x * stride] = std::int16_t((a + 2 * tmp[x] + c + 2) >> 2);
    }
}

/// Dilates one line (stride `stride`, n samples): out bit set where a source bit lies within r.
void dilateLine(std::uint8_t* p, std::size_t stride, int n, std::uint8_t src, std::uint8_t bit,
                int r, std::vector<int>& lastSeen) {
    // Forward pass: distance to the last source voxel at or before x; backward: after x.
    int last = -1000000;
    for (int x = 0; x < n; ++x) {
        if (p[x * stride] & src)
            last = x;
        lastSeen[x] = last;
    }
    int next = 1000000;
    for (int x = n - 1; x >= 0; --x) {
        if (p[x * stride] & src)
            next = x;
        if (x - lastSeen[x] <= r || next - x <= r)
            p[x * stride] |= bit;
    }
}

} // namespace

std::vector<std::int16_t> LumenVolumeOps::smoothBinomial(const std::int16_t* hu, const LumenGrid& g,
                                                         int threads) {
    std::vector<std::int16_t> out(hu, hu + g.voxels());
    const std::size_t sx = 1, sy = std::size_t(g.nx), sz = std::size_t(g.nx) * g.ny;
    // i and j passes slice by slice, k pass row by row.
    parallelFor(g.nz, threads, [&](int k0, int k1) {
        std::vector<int> tmp(std::max(g.nx, g.ny));
        for (int k = k0; k < k1; ++k) {
            for (int j = 0; j < g.ny; ++j)
                smoothLine(&out[g.index(0, j, k)], sx, g.nx, tmp);
            for (int i = 0; i < g.nx; ++i)
                smoothLine(&out[g.index(i, 0, k)], sy, g.ny, tmp);
        }
    });
    parallelFor(g.ny, threads, [&](int j0, int j1) {
        std::vector<int> tmp(g.nz);
        for (int j = j0; j < j1; ++j)
            for (int i = 0; i < g.nx; ++i)
                smoothLine(&out[g.index(i, j, 0)], sz, g.nz, tmp);
    });
    return out;
}

void LumenVolumeOps::dilateBit(std::vector<std::uint8_t>& flags, const LumenGrid& g,
                               std::uint8_t sourceBit, std::uint8_t bit, int r, int threads) {
    if (r <= 0) {
        for (auto& f : flags)
            if (f & sourceBit)
                f |= bit;
        return;
    }
    const std::size_t sy = std::size_t(g.nx), sz = std::size_t(g.nx) * g.ny;
    // The first pass reads sourceBit and writes bit; the later passes grow bit itself.
    parallelFor(g.nz, threads, [&](int k0, int k1) {
        std::vector<int> seen(std::max(g.nx, g.ny));
        for (int k = k0; k < k1; ++k) {
            for (int j = 0; j < g.ny; ++j)
                dilateLine(&flags[g.index(0, j, k)], 1, g.nx, sourceBit, bit, r, seen);
            for (int i = 0; i < g.nx; ++i)
                dilateLine(&flags[g.index(i, 0, k)], sy, g.ny, bit, bit, r, seen);
        }
    });
    parallelFor(g.ny, threads, [&](int j0, int j1) {
        std::vector<int> seen(g.nz);
        for (int j = j0; j < j1; ++j)
            for (int i = 0; i < g.nx; ++i)
                dilateLine(&flags[g.index(i, j, 0)], sz, g.nz, bit, bit, r, seen);
    });
}

} // namespace wvc
