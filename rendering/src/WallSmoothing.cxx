#include "wvc/rendering/WallSmoothing.h"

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
    taps.radius = std::clamp(int(std::ceil(2.0 * sigma)), 1, kMaxRadius); // 99.5 % of the weight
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
    const float clamped = std::clamp(v, -32768.0f, 32767.0f);
    return short(clamped >= 0.0f ? clamped + 0.5f : clamped - 0.5f); // rounded, no libm call
}

/// The x pass, then the y pass, of one z-slice (in place).
void filterSliceXY(short* slice, int nx, int ny, const Taps& tx, const Taps& ty,
                   std::vector<float>& scratch) {
    const int r = std::max(tx.radius, ty.radius);
    const size_t nxy = size_t(nx) * size_t(ny);
    scratch.resize(2 * nxy + size_t(nx + 2 * r));
    float* plane = scratch.data(); // after the x pass
    float* out = plane + nxy;      // after the y pass
    float* padded = out + nxy;     // one row with clamped borders (x pass)
    const float* rows[2 * kMaxRadius + 1];
    for (int j = 0; j < ny; ++j) {
        const short* src = slice + size_t(j) * nx;
        for (int i = -r; i < nx + r; ++i)
            padded[i + r] = float(src[std::clamp(i, 0, nx - 1)]);
        for (int t = 0; t <= 2 * tx.radius; ++t)
            rows[t] = padded + (r - tx.radius) + t;
        filterRow(rows, tx, nx, plane + size_t(j) * nx);
    }
    for (int j = 0; j < ny; ++j) {
        for (int t = 0; t <= 2 * ty.radius; ++t)
            rows[t] = plane + size_t(std::clamp(j + t - ty.radius, 0, ny - 1)) * nx;
        filterRow(rows, ty, nx, out + size_t(j) * nx);
    }
    for (size_t v = 0; v < nxy; ++v)
        slice[v] = toHu(out[v]);
}

/// The z pass of one row index j across all slices (in place).
void filterColumnZ(short* hu, const std::array<int, 3>& dims, int j, const Taps& taps,
                   std::vector<float>& scratch) {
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
        for (int t = 0; t <= 2 * r; ++t)
            rows[t] = stack + size_t(std::clamp(k + t - r, 0, nz - 1)) * nx;
        filterRow(rows, taps, nx, out);
        short* dst = hu + size_t(k) * nxy + size_t(j) * nx;
        for (int i = 0; i < nx; ++i)
            dst[i] = toHu(out[i]);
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
        return {0.6, 0.9, 1.5, 1};
    case WallSmoothingPreset::High:
        return {1.3, 1.9, 3.3, 1};
    case WallSmoothingPreset::Standard:
        break;
    }
    return {0.9, 1.3, 1.8, 1};
}

double WallSmoothingKernel::sigmaAlong(double spacingMm, bool alongZ) const {
    const double cap = alongZ ? maxSigmaZMm : maxSigmaMm;
    return spacingMm > 0.0 ? std::min(sigmaVoxels, cap / spacingMm) : sigmaVoxels;
}

double WallSmoothingKernel::stepScale(const std::array<double, 3>& spacingMm) const {
    if (passes <= 0)
        return 1.0;
    int finest = 0;
    for (int a = 1; a < 3; ++a)
        if (spacingMm[size_t(a)] < spacingMm[size_t(finest)])
            finest = a;
    const double sigma = sigmaAlong(spacingMm[size_t(finest)], finest == 2);
    return std::sqrt(1.0 + passes * sigma * sigma);
}

void WallSmoothing::apply(std::int16_t* hu, const std::array<int, 3>& dims,
                          const std::array<double, 3>& spacingMm, WallSmoothingPreset preset,
                          const std::uint8_t* distance) {
    const WallSmoothingKernel kernel = wallSmoothingKernel(preset);
    if (kernel.passes <= 0 || !hu || dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
        return;
    const Taps tx = spatialTaps(kernel.sigmaAlong(spacingMm[0], false));
    const Taps ty = spatialTaps(kernel.sigmaAlong(spacingMm[1], false));
    const Taps tz = spatialTaps(kernel.sigmaAlong(spacingMm[2], true));
    const size_t nxy = size_t(dims[0]) * size_t(dims[1]);
    for (int pass = 0; pass < kernel.passes; ++pass) {
        parallelFor(dims[2], [&](int k, std::vector<float>& scratch) {
            filterSliceXY(hu + size_t(k) * nxy, dims[0], dims[1], tx, ty, scratch);
        });
        parallelFor(dims[1], [&](int j, std::vector<float>& scratch) {
            filterColumnZ(hu, dims, j, tz, scratch);
        });
    }
    if (distance)
        clampLumen(hu, nxy * size_t(dims[2]), distance);
}

} // namespace wvc
