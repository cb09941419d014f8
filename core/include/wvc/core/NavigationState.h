#pragma once
/// @file NavigationState.h
/// @brief Where a viewer is in the fly-through: a small value type saved per frame so that the
/// server can roll back exactly (paper section 4), plus the pure state transitions.

#include "wvc/core/CenterlineStops.h"

#include <cstdint>

namespace wvc {

/// @brief One viewer's navigation: camera position on the centerline, direction, flip,
/// look-around and zoom offsets (endoscopic) and orbit (overview). Plain data; equality is
/// exact so a restored state reproduces the frame.
struct NavigationState {
    std::int32_t cameraIndex = 0; ///< index into the centerline camera positions
    std::int8_t direction = 1;    ///< +1 rectum to cecum, -1 back towards the rectum
    bool flipped = false;         ///< viewing direction turned by 180 degrees
    float yawDeg = 0.0f;          ///< endoscopic look-around, about the up axis
    float pitchDeg = 0.0f;        ///< endoscopic look-around, about the right axis
    float viewAngleDeg = 70.0f;   ///< endoscopic zoom (perspective view angle)
    float orbitAzimuthDeg = 0.0f; ///< overview camera orbit
    float orbitElevationDeg = 0.0f;
    float overviewZoom = 1.0f; ///< overview dolly factor (>1 closer)

    bool operator==(const NavigationState& o) const {
        return cameraIndex == o.cameraIndex && direction == o.direction && flipped == o.flipped &&
               yawDeg == o.yawDeg && pitchDeg == o.pitchDeg && viewAngleDeg == o.viewAngleDeg &&
               orbitAzimuthDeg == o.orbitAzimuthDeg && orbitElevationDeg == o.orbitElevationDeg &&
               overviewZoom == o.overviewZoom;
    }
    bool operator!=(const NavigationState& o) const { return !(*this == o); }
};

/// Limits applied by the transitions below.
constexpr float kMinViewAngleDeg = 20.0f;
constexpr float kMaxViewAngleDeg = 120.0f;
constexpr float kMaxPitchDeg = 85.0f;
/// Degrees of rotation per pixel of pen drag on a main view of `mainSide` pixels: a drag
/// across the whole main view turns the view by 180 degrees.
inline float degreesPerDragPixel(int mainSide) {
    return 180.0f / static_cast<float>(mainSide);
}

/// One step to the next stop in the state's direction (over the cameras on a bridge across a
/// collapsed segment). Returns false (state unchanged) when there is no further stop.
bool stepAlongCenterline(NavigationState& s, const CenterlineStops& stops);
/// Jumps to a camera index, clamped.
void jumpToCamera(NavigationState& s, int index, int cameraCount);
/// Applies a rotate drag of (dx, dy) frame pixels: look-around for the endoscopic view
/// (yaw, pitch clamped), orbit for the overview. `overview` picks which.
void applyRotateDrag(NavigationState& s, bool overview, float dx, float dy, int mainSide);
/// Applies a zoom drag: dy > 0 (pen down) zooms out. Endoscopic changes the view angle,
/// overview the dolly factor.
void applyZoomDrag(NavigationState& s, bool overview, float dy, int mainSide);

} // namespace wvc
