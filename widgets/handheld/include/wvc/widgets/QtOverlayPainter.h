#pragma once
/// @file QtOverlayPainter.h
/// @brief Draws the server's vector overlays over a frame with QPainter, antialiased.

#include "wvc/core/Overlay.h"

class QPainter;
class QImage;

namespace wvc {

/// @brief Paints an OverlayList whose coordinates are frame pixels onto a painter whose
/// device shows the frame scaled by `scale` (1 = one device pixel per frame pixel). Each item
/// is clipped to its view tile, so a line never spills into a neighbouring view.
class QtOverlayPainter {
public:
    static void paint(QPainter& painter, const OverlayList& overlays, double scale = 1.0);
    /// Convenience: a copy of `frame` with the overlays drawn in (for --save-frames, tests).
    static QImage burnIn(const QImage& frame, const OverlayList& overlays);
};

} // namespace wvc
