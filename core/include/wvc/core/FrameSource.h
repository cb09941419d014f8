#pragma once
/// @file FrameSource.h
/// @brief What the server asks of the renderer, without knowing VTK: one composed frame for a
/// navigation state. The rendering library implements it; remote/server only calls it.

#include "wvc/core/FrameLayout.h"
#include "wvc/core/NavigationState.h"
#include "wvc/core/Overlay.h"
#include "wvc/core/ReadingSummary.h"
#include "wvc/core/RgbImage.h"

#include <optional>
#include <vector>

namespace wvc {

/// @brief A composed frame (paper Fig. 3a) and its vector overlays, with the time spent.
struct ComposedFrame {
    RgbImage image;         ///< FrameLayout(size, main).width() x height(), no overlay burnt in
    OverlayList overlays;   ///< frame pixel coordinates
    double renderMs = 0.0;  ///< rendering the six views
    double composeMs = 0.0; ///< composing them and computing the overlays
};

/// @brief Renders composed frames. All calls come from one thread, the one that owns the
/// OpenGL context (the server's render worker, or the workstation's UI thread).
class FrameSource {
public:
    virtual ~FrameSource() = default;
    /// Number of camera positions on the centerline (>= 2).
    virtual int cameraCount() const = 0;
    /// Which cameras a fly-through stops at (CenterlineStops): empty, the default, means all.
    virtual std::vector<bool> cameraStops() const { return {}; }
    /// Renders the six views for `state` and composes them for `size` and `mainView`.
    virtual ComposedFrame render(const NavigationState& state, FrameSize size,
                                 ViewType mainView) = 0;

    /// The study's reading (how much wall the frames rendered so far have shown), absent
    /// where the source keeps none. Thread-safe: the server asks from its render thread.
    virtual std::optional<ReadingSummary> readingSummary() const { return std::nullopt; }
    /// The state that shows the next missed region (the largest unseen patch not yet looked
    /// at: the camera at the centerline position nearest it, turned to face its centre),
    /// keeping `from`'s direction and zoom; absent when none is left or the source keeps no
    /// reading. The region counts as looked at from then on. Thread-safe: the server's
    /// command thread asks.
    virtual std::optional<NavigationState> missedRegionView(const NavigationState& from) {
        (void)from;
        return std::nullopt;
    }
};

} // namespace wvc
