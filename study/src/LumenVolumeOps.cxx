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

/// [1 2 1]/4 along a line of n samples with stride `stride`, in place (edges clamp).
void smoothLine(std::int16_t* p, int n, std::vector<int>& tmp) {
    if (n < 2)
        return;
    for (int x = 0; x < n; ++x)
        tmp[x] = p[x];
    for (int x = 0; x < n; ++x) {
        const int a = tmp[x > 0 ? x - 1 : 0];
        const int c = tmp[x + 1 < n ? x + 1 : n - 1];
        p[x] = std::int16_t((a + 2 * tmp[x] + c + 2) >> 2);
    }
}

/// [1 2 1]/4 across n rows of nx samples (row t at base + t * rowStride), in place. The rows
/// are copied to `buf` first so every output reads the original neighbours; whole rows at a
/// time keep the memory access sequential.
void smoothAcrossRows(std::int16_t* base, std::size_t rowStride, int n, int nx,
                      std::vector<std::int16_t>& buf) {
    if (n < 2)
        return;
    buf.resize(std::size_t(n) * nx);
    for (int t = 0; t < n; ++t)
        std::copy_n(base + t * rowStride, nx, &buf[std::size_t(t) * nx]);
    for (int t = 0; t < n; ++t) {
        const std::int16_t* a = &buf[std::size_t(t > 0 ? t - 1 : 0) * nx];
        const std::int16_t* b = &buf[std::size_t(t) * nx];
        const std::int16_t* c = &buf[std::size_t(t + 1 < n ? t + 1 : n - 1) * nx];
        std::int16_t* out = base + t * rowStride;
        for (int i = 0; i < nx; ++i)
            out[i] = std::int16_t((a[i] + 2 * b[i] + c[i] + 2) >> 2);
    }
}

/// Dilates one contiguous row: out bit set where a source bit lies within r.
void dilateRow(std::uint8_t* p, int n, std::uint8_t src, std::uint8_t bit, int r,
               std::vector<int>& lastSeen) {
    int last = -1000000;
    for (int x = 0; x < n; ++x) {
        if (p[x] & src)
            last = x;
        lastSeen[x] = last;
    }
    int next = 1000000;
    for (int x = n - 1; x >= 0; --x) {
        if (p[x] & src)
            next = x;
        if (x - lastSeen[x] <= r || next - x <= r)
            p[x] |= bit;
    }
}

/// Dilates across n rows of nx voxels (row t at base + t * rowStride): `bit` is set where a
/// row within r holds `src` at the same i. Source bits are copied to `buf` first.
void dilateAcrossRows(std::uint8_t* base, std::size_t rowStride, int n, int nx, std::uint8_t src,
                      std::uint8_t bit, int r, std::vector<std::uint8_t>& buf) {
    buf.resize(std::size_t(n) * nx);
    for (int t = 0; t < n; ++t) {
        const std::uint8_t* row = base + t * rowStride;
        std::uint8_t* b = &buf[std::size_t(t) * nx];
        for (int i = 0; i < nx; ++i)
            b[i] = row[i] & src;
    }
    std::vector<std::uint8_t> acc(nx);
    for (int t = 0; t < n; ++t) {
        std::fill(acc.begin(), acc.end(), 0);
        for (int u = std::max(0, t - r); u <= std::min(n - 1, t + r); ++u) {
            const std::uint8_t* b = &buf[std::size_t(u) * nx];
            for (int i = 0; i < nx; ++i)
                acc[i] |= b[i];
        }
        std::uint8_t* row = base + t * rowStride;
        for (int i = 0; i < nx; ++i)
            row[i] |= acc[i] ? bit : 0;
    }
}

} // namespace

std::vector<std::int16_t> LumenVolumeOps::smoothBinomial(const std::int16_t* hu, const LumenGrid& g,
                                                         int threads) {
    std::vector<std::int16_t> out(hu, hu + g.voxels());
    const std::size_t sy = std::size_t(g.nx), sz = std::size_t(g.nx) * g.ny;
    // i and j passes slice by slice; the k pass over rows of the same j, j ranges per thread.
    parallelFor(g.nz, threads, [&](int k0, int k1) {
        std::vector<int> tmp(g.nx);
        std::vector<std::int16_t> buf;
        for (int k = k0; k < k1; ++k) {
            for (int j = 0; j < g.ny; ++j)
                smoothLine(&out[g.index(0, j, k)], g.nx, tmp);
            smoothAcrossRows(&out[g.index(0, 0, k)], sy, g.ny, g.nx, buf);
        }
    });
    parallelFor(g.ny, threads, [&](int j0, int j1) {
        std::vector<std::int16_t> buf;
        for (int j = j0; j < j1; ++j)
            smoothAcrossRows(&out[g.index(0, j, 0)], sz, g.nz, g.nx, buf);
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
        std::vector<int> seen(g.nx);
        std::vector<std::uint8_t> buf;
        for (int k = k0; k < k1; ++k) {
            for (int j = 0; j < g.ny; ++j)
                dilateRow(&flags[g.index(0, j, k)], g.nx, sourceBit, bit, r, seen);
            dilateAcrossRows(&flags[g.index(0, 0, k)], sy, g.ny, g.nx, bit, bit, r, buf);
        }
    });
    parallelFor(g.ny, threads, [&](int j0, int j1) {
        std::vector<std::uint8_t> buf;
        for (int j = j0; j < j1; ++j)
            dilateAcrossRows(&flags[g.index(0, j, 0)], sz, g.nz, g.nx, bit, bit, r, buf);
    });
}

} // namespace wvc
