#pragma once
/// @file OverlayPainter.h
/// @brief Draws an OverlayList into an RgbImage with antialiasing: what a client does on
/// screen, used by `wvc-render --overlay` and by tests. Each item stays inside its clip.

#include "wvc/core/Overlay.h"
#include "wvc/core/RgbImage.h"

namespace wvc {

/// @brief A small software rasterizer for overlay vectors: polylines of a given width and
/// cross, circle and dot markers, coverage-based antialiasing, alpha from the item colour.
class OverlayPainter {
public:
    /// Draws every polyline, then every marker, of `overlays` into `image` (frame pixels).
    static void paint(RgbImage& image, const OverlayList& overlays);
    static void paint(RgbImage& image, const OverlayPolyline& line);
    static void paint(RgbImage& image, const OverlayMarker& marker);
};

} // namespace wvc
