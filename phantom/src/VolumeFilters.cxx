#include "VolumeFilters.h"

#include <algorithm>
#include <cmath>
#include <random>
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

/// Blurs one contiguous row in place through `line` scratch (edges clamped).
void blurRow(std::int16_t* data, int count, const std::vector<float>& w, std::vector<float>& line) {
    const int radius = static_cast<int>(w.size() / 2);
    line.assign(data, data + count);
    for (int i = 0; i < count; ++i) {
        float acc = 0;
        if (i >= radius && i + radius < count) {
            for (int d = -radius; d <= radius; ++d)
                acc += w[d + radius] * line[i + d];
        } else {
            for (int d = -radius; d <= radius; ++d)
                acc += w[d + radius] * line[std::clamp(i + d, 0, count - 1)];
        }
        data[i] = roundToShort(acc);
    }
}

/// Blurs `count` planes of `planeSize` values (rows of a slice, or slices of a volume) along
/// the plane index, keeping a ring of the original planes in reach.
void blurPlanes(std::int16_t* data, int count, std::size_t planeSize, const std::vector<float>& w) {
    const int radius = static_cast<int>(w.size() / 2);
    const int ringSize = 2 * radius + 1;
    std::vector<std::int16_t> original(planeSize * ringSize);
    const auto ring = [&](int k) { return original.data() + (k % ringSize) * planeSize; };
    const auto keep = [&](int k) {
        std::copy(data + k * planeSize, data + (k + 1) * planeSize, ring(k));
    };
    for (int k = 0; k < std::min(radius, count); ++k)
        keep(k);
    std::vector<float> acc(planeSize);
    for (int k = 0; k < count; ++k) {
        if (k + radius < count)
            keep(k + radius);
        std::fill(acc.begin(), acc.end(), 0.0f);
        for (int d = -radius; d <= radius; ++d) {
            const std::int16_t* src = ring(std::clamp(k + d, 0, count - 1));
            const float wd = w[d + radius];
            for (std::size_t v = 0; v < planeSize; ++v)
                acc[v] += wd * src[v];
        }
        std::int16_t* out = data + k * planeSize;
        for (std::size_t v = 0; v < planeSize; ++v)
            out[v] = roundToShort(acc[v]);
    }
}

/// Inverse standard normal CDF by bisection on erfc (used once to build the noise table).
double normalQuantile(double p) {
    double lo = -10, hi = 10;
    for (int it = 0; it < 44; ++it) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

/// 65536 equiprobable normal values: a 16-bit random index gives a N(0, 1) sample.
const std::vector<float>& normalTable() {
    static const std::vector<float> table = [] {
        std::vector<float> t(65536);
        for (int i = 0; i < 65536; ++i)
            t[i] = static_cast<float>(normalQuantile((i + 0.5) / 65536.0));
        return t;
    }();
    return table;
}

} // namespace

void VolumeFilters::gaussianBlur(std::int16_t* data, const VolumeGrid& g, const Vec3& sigma) {
    const std::size_t slice = g.sliceSize();
    if (sigma.x > 0) {
        const auto w = gaussianKernel(sigma.x);
        std::vector<float> line;
        for (std::size_t row = 0; row < static_cast<std::size_t>(g.ny) * g.nz; ++row)
            blurRow(data + row * g.nx, g.nx, w, line);
    }
    if (sigma.y > 0) {
        const auto w = gaussianKernel(sigma.y);
        for (int k = 0; k < g.nz; ++k)
            blurPlanes(data + k * slice, g.ny, g.nx, w);
    }
    if (sigma.z > 0)
        blurPlanes(data, g.nz, slice, gaussianKernel(sigma.z));
}

void VolumeFilters::addNoise(std::int16_t* data, std::size_t count, double sigmaHu,
                             std::uint32_t seed) {
    // mt19937's output is fixed by the standard; each 32-bit draw gives two table indices.
    std::mt19937 engine(seed);
    const std::vector<float>& table = normalTable();
    const float s = static_cast<float>(sigmaHu);
    const auto apply = [&](std::size_t v, std::uint32_t bits) {
        const float value = data[v] + s * table[bits & 0xffffu];
        data[v] = static_cast<std::int16_t>(std::lround(std::clamp(value, -1024.0f, 3071.0f)));
    };
    std::size_t v = 0;
    for (; v + 1 < count; v += 2) {
        const std::uint32_t bits = engine();
        apply(v, bits);
        apply(v + 1, bits >> 16);
    }
    if (v < count)
        apply(v, engine());
}

} // namespace wvc
