#pragma once
/// @file Overlay.h
/// @brief Vector overlays (paper section 3): drawn by the client over the image, never burnt
/// into it. Coordinates are frame pixels: origin at the top-left of the composed frame, x to
/// the right, y down, pixel centres at +0.5.

#include <array>
#include <cstdint>
#include <vector>

namespace wvc {

/// @brief 8-bit RGBA colour of an overlay item.
struct OverlayColor {
    std::uint8_t r = 255, g = 255, b = 0, a = 255;
    bool operator==(const OverlayColor& o) const {
        return r == o.r && g == o.g && b == o.b && a == o.a;
    }
};

/// @brief Rectangle in frame pixels to which an overlay item is clipped (its view's tile).
struct OverlayClip {
    int x = 0, y = 0, width = 0, height = 0;
    bool operator==(const OverlayClip& o) const {
        return x == o.x && y == o.y && width == o.width && height == o.height;
    }
};

/// @brief An open polyline, e.g. the visible part of the centerline.
struct OverlayPolyline {
    OverlayColor color;
    float width = 2.0f; ///< line width in frame pixels
    OverlayClip clip;
    std::vector<std::array<float, 2>> points;
    bool operator==(const OverlayPolyline& o) const {
        return color == o.color && width == o.width && clip == o.clip && points == o.points;
    }
};

/// @brief A point marker, e.g. the camera position in a slice.
struct OverlayMarker {
    enum class Shape : std::uint8_t { Cross = 0, Circle = 1, Dot = 2 };
    Shape shape = Shape::Cross;
    OverlayColor color;
    OverlayClip clip;
    float x = 0, y = 0;
    float size = 6.0f; ///< half extent (cross) or radius (circle, dot) in frame pixels
    bool operator==(const OverlayMarker& o) const {
        return shape == o.shape && color == o.color && clip == o.clip && x == o.x && y == o.y &&
               size == o.size;
    }
};

/// @brief Everything drawn over one composed frame.
struct OverlayList {
    std::vector<OverlayPolyline> polylines;
    std::vector<OverlayMarker> markers;
    bool empty() const { return polylines.empty() && markers.empty(); }
    bool operator==(const OverlayList& o) const {
        return polylines == o.polylines && markers == o.markers;
    }
};

} // namespace wvc
