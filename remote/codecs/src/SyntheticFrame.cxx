/// @file SyntheticFrame.cxx
/// @brief Rendering-like test images: an endoscopic-looking tube, CT-like slices, a shaded
/// overview blob, all on dark backgrounds.

#include "wvc/codecs/SyntheticFrame.h"

#include <algorithm>
#include <cmath>

namespace wvc {
namespace {

/// @brief Small deterministic generator (xorshift32).
struct Noise {
    std::uint32_t state;
    explicit Noise(unsigned seed) : state(seed * 2654435761u + 0x9e3779b9u) {
        if (!state)
            state = 1;
    }
    float next() { // uniform in [0, 1)
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        return static_cast<float>(state >> 8) / 16777216.0f;
    }
};

/// Smooth value noise in [0, 1) on a grid of `cell` pixels (bilinear between hashed corners).
float valueNoise(int x, int y, int cell, unsigned seed) {
    auto corner = [seed](int cx, int cy) {
        std::uint32_t h = static_cast<std::uint32_t>(cx) * 73856093u ^
                          static_cast<std::uint32_t>(cy) * 19349663u ^ seed * 83492791u;
        h ^= h >> 13;
        h *= 0x5bd1e995u;
        h ^= h >> 15;
        return static_cast<float>(h & 0xffff) / 65536.0f;
    };
    const int cx = x / cell, cy = y / cell;
    const float fx = float(x % cell) / cell, fy = float(y % cell) / cell;
    const float top = corner(cx, cy) * (1 - fx) + corner(cx + 1, cy) * fx;
    const float bottom = corner(cx, cy + 1) * (1 - fx) + corner(cx + 1, cy + 1) * fx;
    return top * (1 - fy) + bottom * fy;
}

struct Tile {
    int x0, y0, w, h;
};

void put(RgbImage& img, int x, int y, float r, float g, float b) {
    std::uint8_t* p = img.row(y) + x * 3;
    p[0] = static_cast<std::uint8_t>(std::clamp(r, 0.0f, 255.0f));
    p[1] = static_cast<std::uint8_t>(std::clamp(g, 0.0f, 255.0f));
    p[2] = static_cast<std::uint8_t>(std::clamp(b, 0.0f, 255.0f));
}

/// Looking down a pink tube with haustral folds; the far end is dark.
void drawEndoscopic(RgbImage& img, const Tile& t, unsigned seed) {
    const float cx = t.w * (0.45f + 0.1f * std::sin(float(seed))), cy = t.h * 0.5f;
    const float folds = 5.0f + float(seed % 3);
    for (int y = 0; y < t.h; ++y)
        for (int x = 0; x < t.w; ++x) {
            const float dx = (x - cx) / t.w, dy = (y - cy) / t.h;
            const float r = std::sqrt(dx * dx + dy * dy) + 1e-4f;
            const float angle = std::atan2(dy, dx);
            const float depth = 1.0f / r;
            float shade = std::clamp(r * 2.2f, 0.0f, 1.0f);
            shade *= 0.75f + 0.25f * std::cos(depth * 0.9f + folds * 0.2f * std::sin(angle * 3));
            // A hard-edged fold rim: brighter band where the fold faces the light.
            if (std::fmod(depth * 0.35f + angle * 0.05f, 1.0f) < 0.08f)
                shade *= 1.25f;
            // Mucosa texture: fine bumps, as a volume rendering of real CT shows.
            shade *= 0.9f + 0.1f * valueNoise(x, y, 3, seed) + 0.06f * valueNoise(x, y, 11, seed);
            const float hi = std::pow(std::max(0.0f, std::cos(angle - 0.8f)), 40.0f) * shade;
            put(img, t.x0 + x, t.y0 + y, 235 * shade + 60 * hi, 150 * shade + 60 * hi,
                130 * shade + 60 * hi);
        }
}

/// A grey CT-like slice: body disc, brighter organs, dark gas, grain.
void drawSlice(RgbImage& img, const Tile& t, unsigned seed) {
    Noise noise(seed);
    const float ox = 0.5f + 0.05f * std::sin(seed * 1.7f), oy = 0.5f;
    for (int y = 0; y < t.h; ++y)
        for (int x = 0; x < t.w; ++x) {
            const float u = float(x) / t.w - ox, v = float(y) / t.h - oy;
            float grey = 0.0f;
            if (u * u / 0.18f + v * v / 0.12f < 1.0f)
                grey = 110.0f + 20.0f * std::sin(u * 9.0f) * std::cos(v * 7.0f);
            if ((u - 0.12f) * (u - 0.12f) + v * v < 0.01f)
                grey = 170.0f; // an organ
            if ((u + 0.15f) * (u + 0.15f) + (v + 0.05f) * (v + 0.05f) < 0.006f)
                grey = 8.0f; // gas in the colon
            if (grey > 0.0f)
                grey += (noise.next() - 0.5f) * 18.0f;
            put(img, t.x0 + x, t.y0 + y, grey, grey, grey);
        }
}

/// A Phong-shaded tube-like surface on black, as the colon overview.
void drawOverview(RgbImage& img, const Tile& t, unsigned seed) {
    for (int y = 0; y < t.h; ++y)
        for (int x = 0; x < t.w; ++x) {
            const float u = 2.0f * x / t.w - 1.0f, v = 2.0f * y / t.h - 1.0f;
            const float path = 0.45f * std::sin(3.0f * u + float(seed)) - v;
            const float d = std::fabs(path) / 0.22f;
            if (d >= 1.0f || std::fabs(u) > 0.9f) {
                put(img, t.x0 + x, t.y0 + y, 0, 0, 0);
                continue;
            }
            const float nz = std::sqrt(1.0f - d * d);
            const float spec = std::pow(nz, 30.0f);
            put(img, t.x0 + x, t.y0 + y, 200 * nz + 55 * spec, 120 * nz + 55 * spec,
                90 * nz + 55 * spec);
        }
}

} // namespace

RgbImage makeSyntheticFrame(int width, int height, unsigned seed) {
    RgbImage img(std::max(1, width), std::max(1, height));
    const int mainSide = std::min(img.width, img.height);
    drawEndoscopic(img, Tile{0, 0, img.width, mainSide}, seed);
    const int rest = img.height - mainSide;
    if (rest <= 0)
        return img;
    for (int i = 0; i < 5; ++i) {
        const int x0 = img.width * i / 5, x1 = img.width * (i + 1) / 5;
        const Tile t{x0, mainSide, x1 - x0, rest};
        if (t.w <= 0)
            continue;
        if (i == 4)
            drawOverview(img, t, seed + i);
        else
            drawSlice(img, t, seed * 7 + i);
    }
    return img;
}

} // namespace wvc
