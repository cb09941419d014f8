#include "VolumeFilters.h"

#include "PhantomRandom.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace wvc {

namespace {

std::vector<float> gaussianKernel(double sigma) {
    const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
    std::vector<float> w(2 * radius + 1);
    double sum = 0;
    for (int d = -radius; d <= radius; ++d) {
        const double v = std::exp(-0.5 * d * d / (sigma * sigma));
        w[d + radius] = static_cast<float>(v);
        sum += v;
    }
    for (float& v : w)
        v = static_cast<float>(v / sum);
    return w;
}

std::int16_t roundToShort(float v) {
    return static_cast<std::int16_t>(std::lround(std::clamp(v, -32768.0f, 32767.0f)));
}

/// Blurs `count` values spaced `stride` apart, starting at `data`, through `line` scratch.
void blurLine(std::int16_t* data, int count, std::size_t stride, const std::vector<float>& w,
              std::vector<float>& line) {
    const int radius = static_cast<int>(w.size() / 2);
    line.resize(count);
    for (int i = 0; i < count; ++i)
        line[i] = data[i * stride];
    for (int i = 0; i < count; ++i) {
        float acc = 0;
        for (int d = -radius; d <= radius; ++d) {
            const int q = std::clamp(i + d, 0, count - 1);
            acc += w[d + radius] * line[q];
        }
        data[i * stride] = roundToShort(acc);
    }
}

} // namespace

void VolumeFilters::gaussianBlur(std::int16_t* data, const VolumeGrid& g, const Vec3& sigma) {
    std::vector<float> line;
    const std::size_t slice = g.sliceSize();
    if (sigma.x > 0) {
        const auto w = gaussianKernel(sigma.x);
        for (std::size_t row = 0; row < static_cast<std::size_t>(g.ny) * g.nz; ++row)
            blurLine(data + row * g.nx, g.nx, 1, w, line);
    }
    if (sigma.y > 0) {
        const auto w = gaussianKernel(sigma.y);
        for (int k = 0; k < g.nz; ++k)
            for (int i = 0; i < g.nx; ++i)
                blurLine(data + k * slice + i, g.ny, g.nx, w, line);
    }
    if (sigma.z > 0) {
        // Along z, a whole slice at a time, keeping a copy of the original slices in reach.
        const auto w = gaussianKernel(sigma.z);
        const int radius = static_cast<int>(w.size() / 2);
        std::vector<std::int16_t> original(slice * g.nz > 0 ? slice * (2 * radius + 1) : 0);
        const auto ring = [&](int k) { return original.data() + (k % (2 * radius + 1)) * slice; };
        for (int k = 0; k < std::min(radius, g.nz); ++k)
            std::copy(data + k * slice, data + (k + 1) * slice, ring(k));
        std::vector<float> acc(slice);
        for (int k = 0; k < g.nz; ++k) {
            if (k + radius < g.nz)
                std::copy(data + (k + radius) * slice, data + (k + radius + 1) * slice,
                          ring(k + radius));
            std::fill(acc.begin(), acc.end(), 0.0f);
            for (int d = -radius; d <= radius; ++d) {
                const std::int16_t* src = ring(std::clamp(k + d, 0, g.nz - 1));
                const float wd = w[d + radius];
                for (std::size_t v = 0; v < slice; ++v)
                    acc[v] += wd * src[v];
            }
            for (std::size_t v = 0; v < slice; ++v)
                data[k * slice + v] = roundToShort(acc[v]);
        }
    }
}

void VolumeFilters::addNoise(std::int16_t* data, std::size_t count, double sigmaHu,
                             std::uint32_t seed) {
    PhantomRandom rng(seed);
    const float s = static_cast<float>(sigmaHu);
    for (std::size_t v = 0; v < count; ++v) {
        const float value = data[v] + s * rng.normalFast();
        data[v] = static_cast<std::int16_t>(std::lround(std::clamp(value, -1024.0f, 3071.0f)));
    }
}

} // namespace wvc
