#include "wvc/rendering/WallSmoothing.h"

#include "WallBand.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

namespace wvc {

namespace {

constexpr int kMaxRadius = 4;

/// The 1D taps of a Gaussian of `sigma` voxels, |t| <= radius, normalised.
struct Taps {
    int radius = 0;
    float weight[2 * kMaxRadius + 1] = {};
};

Taps spatialTaps(double sigma) {
    Taps taps;
    taps.radius = std::clamp(int(std::ceil(2.5 * sigma)), 1, kMaxRadius);
    double sum = 0.0;
    for (int t = -taps.radius; t <= taps.radius; ++t)
        sum += std::exp(-0.5 * t * t / (sigma * sigma));
    for (int t = -taps.radius; t <= taps.radius; ++t)
        taps.weight[t + taps.radius] = float(std::exp(-0.5 * t * t / (sigma * sigma)) / sum);
    return taps;
}

/// out[i] = sum_t w_t rows[t][i] over the 2 radius + 1 rows `rows` (weights sum to 1).
void filterRow(const float* const* rows, const Taps& taps, int n, float* out) {
    std::fill(out, out + n, 0.0f);
    for (int t = 0; t <= 2 * taps.radius; ++t) {
        const float* row = rows[t];
        const float w = taps.weight[t];
        for (int i = 0; i < n; ++i)
            out[i] += w * row[i];
    }
}

/// Runs fn(item, scratch) for item in [0, count) on all cores, each thread with its scratch.
template <class Fn> void parallelFor(int count, Fn fn) {
    const int threads = std::clamp(int(std::thread::hardware_concurrency()), 1, 16);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            std::vector<float> scratch;
            for (int item = t; item < count; item += threads)
                fn(item, scratch);
        });
    for (auto& thread : pool)
        thread.join();
}

short toHu(float v) {
    return short(std::clamp(std::lround(v), -32768l, 32767l));
}

/// The voxels the filter changes: all (no band), or those of `band` (1) in a row.
struct RowSpan {
    int first = 0, last = -1; ///< inclusive; empty when last < first
};

RowSpan spanOf(const std::uint8_t* band, int n) {
    RowSpan span;
    if (!band) {
        span.last = n - 1;
        return span;
    }
    while (span.first < n && !band[span.first])
        ++span.first;
    span.last = n - 1;
    while (span.last >= span.first && !band[span.last])
        --span.last;
    return span;
}

/// Filters `span` of a row from its taps into out (out[i] for i in the span).
void filterSpan(const float* const* rows, const Taps& taps, const RowSpan& span, float* out) {
    if (span.last < span.first)
        return;
    const float* shifted[2 * kMaxRadius + 1];
    for (int t = 0; t <= 2 * taps.radius; ++t)
        shifted[t] = rows[t] + span.first;
    filterRow(shifted, taps, span.last - span.first + 1, out + span.first);
}

/// The x pass, then the y pass, of one z-slice (in place; only band voxels change).
void filterSliceXY(short* slice, const std::uint8_t* band, int nx, int ny, const Taps& taps,
                   std::vector<float>& scratch) {
    const int r = taps.radius;
    const size_t nxy = size_t(nx) * size_t(ny);
    if (band && std::find(band, band + nxy, std::uint8_t(1)) == band + nxy)
        return;
    scratch.resize(2 * nxy + size_t(nx + 2 * r));
    float* plane = scratch.data(); // the slice as floats, then after the x pass
    float* out = plane + nxy;      // the y pass's rows
    float* padded = out + nxy;     // one row with clamped borders (x pass)
    std::copy(slice, slice + nxy, plane);
    const float* rows[2 * kMaxRadius + 1];
    for (int j = 0; j < ny; ++j) {
        const RowSpan span = spanOf(band ? band + size_t(j) * nx : nullptr, nx);
        if (span.last < span.first)
            continue;
        const short* src = slice + size_t(j) * nx;
        for (int i = -r; i < nx + r; ++i)
            padded[i + r] = float(src[std::clamp(i, 0, nx - 1)]);
        for (int t = 0; t <= 2 * r; ++t)
            rows[t] = padded + t;
        filterSpan(rows, taps, span, plane + size_t(j) * nx);
    }
    std::copy(plane, plane + nxy, out);
    for (int j = 0; j < ny; ++j) {
        const RowSpan span = spanOf(band ? band + size_t(j) * nx : nullptr, nx);
        for (int t = 0; t <= 2 * r; ++t)
            rows[t] = plane + size_t(std::clamp(j + t - r, 0, ny - 1)) * nx;
        filterSpan(rows, taps, span, out + size_t(j) * nx);
    }
    for (size_t v = 0; v < nxy; ++v)
        if (!band || band[v])
            slice[v] = toHu(out[v]);
}

/// The z pass of one row index j across all slices (in place; only band voxels change).
void filterColumnZ(short* hu, const std::uint8_t* band, const std::array<int, 3>& dims, int j,
                   const Taps& taps, std::vector<float>& scratch) {
    const int nx = dims[0], nz = dims[2], r = taps.radius;
    const size_t nxy = size_t(nx) * size_t(dims[1]);
    scratch.resize(size_t(nz) * nx + size_t(nx));
    float* stack = scratch.data();
    float* out = stack + size_t(nz) * nx;
    for (int k = 0; k < nz; ++k) {
        const short* src = hu + size_t(k) * nxy + size_t(j) * nx;
        std::copy(src, src + nx, stack + size_t(k) * nx);
    }
    const float* rows[2 * kMaxRadius + 1];
    for (int k = 0; k < nz; ++k) {
        const size_t offset = size_t(k) * nxy + size_t(j) * nx;
        const RowSpan span = spanOf(band ? band + offset : nullptr, nx);
        if (span.last < span.first)
            continue;
        for (int t = 0; t <= 2 * r; ++t)
            rows[t] = stack + size_t(std::clamp(k + t - r, 0, nz - 1)) * nx;
        filterSpan(rows, taps, span, out);
        for (int i = span.first; i <= span.last; ++i)
            if (!band || band[offset + i])
                hu[offset + i] = toHu(out[i]);
    }
}

void clampLumen(short* hu, size_t count, const std::uint8_t* distance) {
    for (size_t v = 0; v < count; ++v)
        if (distance[v] >= WallSmoothing::kClampedDistance)
            hu[v] = std::min(hu[v], WallSmoothing::kLumenCeilingHu);
}

} // namespace

const char* wallSmoothingPresetName(WallSmoothingPreset preset) {
    switch (preset) {
    case WallSmoothingPreset::Off:
        return "off";
    case WallSmoothingPreset::Low:
        return "low";
    case WallSmoothingPreset::High:
        return "high";
    case WallSmoothingPreset::Standard:
        break;
    }
    return "standard";
}

const char* wallSmoothingPresetTitle(WallSmoothingPreset preset) {
    switch (preset) {
    case WallSmoothingPreset::Off:
        return "Wall smoothing: off (raw CT)";
    case WallSmoothingPreset::Low:
        return "Wall smoothing: low";
    case WallSmoothingPreset::High:
        return "Wall smoothing: high";
    case WallSmoothingPreset::Standard:
        break;
    }
    return "Wall smoothing: standard";
}

std::optional<WallSmoothingPreset> parseWallSmoothingPreset(const std::string& name) {
    for (int i = 0; i < kWallSmoothingPresetCount; ++i) {
        const auto preset = static_cast<WallSmoothingPreset>(i);
        if (name == wallSmoothingPresetName(preset))
            return preset;
    }
    return std::nullopt;
}

WallSmoothingKernel wallSmoothingKernel(WallSmoothingPreset preset) {
    switch (preset) {
    case WallSmoothingPreset::Off:
        return {};
    case WallSmoothingPreset::Low:
        return {0.6, 1};
    case WallSmoothingPreset::High:
        return {1.3, 1};
    case WallSmoothingPreset::Standard:
        break;
    }
    return {0.9, 1};
}

void WallSmoothing::apply(std::int16_t* hu, const std::array<int, 3>& dims,
                          WallSmoothingPreset preset, const std::uint8_t* distance) {
    const WallSmoothingKernel kernel = wallSmoothingKernel(preset);
    if (kernel.passes <= 0 || !hu || dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
        return;
    const Taps taps = spatialTaps(kernel.sigmaVoxels);
    const size_t nxy = size_t(dims[0]) * size_t(dims[1]);
    const std::vector<std::uint8_t> band =
        distance ? WallBand::compute(distance, dims, WallSmoothing::kBandVoxels)
                 : std::vector<std::uint8_t>();
    const std::uint8_t* inBand = band.empty() ? nullptr : band.data();
    for (int pass = 0; pass < kernel.passes; ++pass) {
        parallelFor(dims[2], [&](int k, std::vector<float>& scratch) {
            filterSliceXY(hu + size_t(k) * nxy, inBand ? inBand + size_t(k) * nxy : nullptr,
                          dims[0], dims[1], taps, scratch);
        });
        parallelFor(dims[1], [&](int j, std::vector<float>& scratch) {
            filterColumnZ(hu, inBand, dims, j, taps, scratch);
        });
    }
    if (distance)
        clampLumen(hu, nxy * size_t(dims[2]), distance);
}

} // namespace wvc
