#pragma once
/// @file NavigationMarkColors.h
/// @brief The colours of the navigation marks: the same in the workstation's views (VTK
/// actors, QPainter) and in the vector overlays served to handheld viewers.

#include "wvc/core/Overlay.h"

namespace wvc {

/// @brief One palette for the centerline, the camera on the overview and the camera on the
/// slices, so that a radiologist sees the same marks on the desktop and on a handheld.
struct NavigationMarkColors {
    static constexpr OverlayColor kCenterline{0, 220, 255, 255};     ///< cyan: clear on pink walls
    static constexpr OverlayColor kOverviewCamera{60, 255, 60, 255}; ///< green on the cyan path
    static constexpr OverlayColor kSliceCamera{255, 220, 0, 255};    ///< yellow on grey CT
    /// The wall a reading has not seen, on the overview: magenta, far from the flesh pink,
    /// the cyan path and the green camera.
    static constexpr OverlayColor kUnseenWall{230, 30, 200, 255};
    /// A channel as VTK's 0..1 colour component.
    static constexpr double unit(std::uint8_t channel) { return channel / 255.0; }
};

} // namespace wvc
