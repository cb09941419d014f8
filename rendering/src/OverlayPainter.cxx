#include "wvc/rendering/OverlayPainter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace wvc {

namespace {

using Point = std::array<float, 2>;

/// Pixel rectangle [x0, x1) x [y0, y1): the clip intersected with the image.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
};

PixelRect clipRect(const RgbImage& image, const OverlayClip& clip) {
    PixelRect r;
    const bool whole = clip.width <= 0 || clip.height <= 0;
    r.x0 = whole ? 0 : std::max(0, clip.x);
    r.y0 = whole ? 0 : std::max(0, clip.y);
    r.x1 = whole ? image.width : std::min(image.width, clip.x + clip.width);
    r.y1 = whole ? image.height : std::min(image.height, clip.y + clip.height);
    return r;
}

float segmentDistance(float px, float py, const Point& a, const Point& b) {
    const float dx = b[0] - a[0], dy = b[1] - a[1];
    const float len2 = dx * dx + dy * dy;
    float t = len2 > 0.0f ? ((px - a[0]) * dx + (py - a[1]) * dy) / len2 : 0.0f;
    t = std::clamp(t, 0.0f, 1.0f);
    const float ex = px - (a[0] + t * dx), ey = py - (a[1] + t * dy);
    return std::sqrt(ex * ex + ey * ey);
}

/// Coverage of a pixel by a stroke of half width `hw` at distance `d` from its axis (a one
/// pixel wide linear ramp across the edge).
float strokeCoverage(float d, float hw) {
    return std::clamp(hw + 0.5f - d, 0.0f, 1.0f);
}

/// Coverage mask over a rectangle, max-combined so overlapping strokes blend once.
class CoverageMask {
public:
    explicit CoverageMask(const PixelRect& r)
        : r_(r), w_(r.x1 - r.x0), cover_(static_cast<size_t>(w_) * (r.y1 - r.y0), 0.0f) {}

    void addSegment(const Point& a, const Point& b, float halfWidth) {
        const float pad = halfWidth + 1.0f;
        const int x0 = std::max(r_.x0, static_cast<int>(std::floor(std::min(a[0], b[0]) - pad)));
        const int x1 = std::min(r_.x1, static_cast<int>(std::ceil(std::max(a[0], b[0]) + pad)));
        const int y0 = std::max(r_.y0, static_cast<int>(std::floor(std::min(a[1], b[1]) - pad)));
        const int y1 = std::min(r_.y1, static_cast<int>(std::ceil(std::max(a[1], b[1]) + pad)));
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                const float c =
                    strokeCoverage(segmentDistance(x + 0.5f, y + 0.5f, a, b), halfWidth);
                float& dst = at(x, y);
                dst = std::max(dst, c);
            }
    }
    void addRing(float cx, float cy, float radius, float halfWidth, bool filled) {
        const float pad = radius + halfWidth + 1.0f;
        for (int y = std::max(r_.y0, static_cast<int>(cy - pad));
             y < std::min(r_.y1, static_cast<int>(cy + pad) + 1); ++y)
            for (int x = std::max(r_.x0, static_cast<int>(cx - pad));
                 x < std::min(r_.x1, static_cast<int>(cx + pad) + 1); ++x) {
                const float d = std::hypot(x + 0.5f - cx, y + 0.5f - cy);
                const float c = filled ? std::clamp(radius + 0.5f - d, 0.0f, 1.0f)
                                       : strokeCoverage(std::abs(d - radius), halfWidth);
                float& dst = at(x, y);
                dst = std::max(dst, c);
            }
    }
    void blendInto(RgbImage& image, const OverlayColor& color) const {
        const float alpha = color.a / 255.0f;
        const float rgb[3] = {static_cast<float>(color.r), static_cast<float>(color.g),
                              static_cast<float>(color.b)};
        for (int y = r_.y0; y < r_.y1; ++y) {
            std::uint8_t* row = image.row(y);
            for (int x = r_.x0; x < r_.x1; ++x) {
                const float a = cover_[index(x, y)] * alpha;
                if (a <= 0.0f)
                    continue;
                for (int c = 0; c < 3; ++c) {
                    std::uint8_t& px = row[x * 3 + c];
                    px = static_cast<std::uint8_t>(std::lround(px + (rgb[c] - px) * a));
                }
            }
        }
    }

private:
    size_t index(int x, int y) const { return static_cast<size_t>(y - r_.y0) * w_ + (x - r_.x0); }
    float& at(int x, int y) { return cover_[index(x, y)]; }

    PixelRect r_;
    int w_;
    std::vector<float> cover_;
};

} // namespace

void OverlayPainter::paint(RgbImage& image, const OverlayList& overlays) {
    for (const auto& line : overlays.polylines)
        paint(image, line);
    for (const auto& marker : overlays.markers)
        paint(image, marker);
}

void OverlayPainter::paint(RgbImage& image, const OverlayPolyline& line) {
    const PixelRect r = clipRect(image, line.clip);
    if (r.empty() || line.points.empty())
        return;
    CoverageMask mask(r);
    const float hw = std::max(0.25f, 0.5f * line.width);
    if (line.points.size() == 1)
        mask.addSegment(line.points[0], line.points[0], hw);
    for (size_t i = 1; i < line.points.size(); ++i)
        mask.addSegment(line.points[i - 1], line.points[i], hw);
    mask.blendInto(image, line.color);
}

void OverlayPainter::paint(RgbImage& image, const OverlayMarker& m) {
    const PixelRect r = clipRect(image, m.clip);
    if (r.empty())
        return;
    CoverageMask mask(r);
    const float s = std::max(1.0f, m.size);
    const float hw = std::max(0.5f, s / 6.0f);
    switch (m.shape) {
    case OverlayMarker::Shape::Cross:
        mask.addSegment({m.x - s, m.y}, {m.x + s, m.y}, hw);
        mask.addSegment({m.x, m.y - s}, {m.x, m.y + s}, hw);
        break;
    case OverlayMarker::Shape::Circle:
        mask.addRing(m.x, m.y, s, hw, false);
        break;
    case OverlayMarker::Shape::Dot:
        mask.addRing(m.x, m.y, s, 0.0f, true);
        break;
    }
    mask.blendInto(image, m.color);
}

} // namespace wvc
