#include "wvc/core/NavigationState.h"

#include <algorithm>
#include <cmath>

namespace wvc {

bool stepAlongCenterline(NavigationState& s, const CenterlineStops& stops) {
    const int next = stops.nextStop(s.cameraIndex, s.direction);
    if (next < 0)
        return false;
    s.cameraIndex = next;
    return true;
}

void jumpToCamera(NavigationState& s, int index, int cameraCount) {
    s.cameraIndex = std::clamp(index, 0, std::max(0, cameraCount - 1));
}

namespace {
float wrapDegrees(float a) {
    a = std::fmod(a, 360.0f);
    if (a > 180.0f)
        a -= 360.0f;
    if (a <= -180.0f)
        a += 360.0f;
    return a;
}
} // namespace

void applyRotateDrag(NavigationState& s, bool overview, float dx, float dy, int mainSide) {
    const float k = degreesPerDragPixel(mainSide);
    if (overview) {
        s.orbitAzimuthDeg = wrapDegrees(s.orbitAzimuthDeg - dx * k);
        s.orbitElevationDeg = std::clamp(s.orbitElevationDeg + dy * k, -kMaxPitchDeg, kMaxPitchDeg);
    } else {
        s.yawDeg = wrapDegrees(s.yawDeg - dx * k);
        s.pitchDeg = std::clamp(s.pitchDeg - dy * k, -kMaxPitchDeg, kMaxPitchDeg);
    }
}

void applyZoomDrag(NavigationState& s, bool overview, float dy, int mainSide) {
    const float factor = std::pow(2.0f, dy / static_cast<float>(mainSide) * 2.0f);
    if (overview)
        s.overviewZoom = std::clamp(s.overviewZoom / factor, 0.25f, 8.0f);
    else
        s.viewAngleDeg = std::clamp(s.viewAngleDeg * factor, kMinViewAngleDeg, kMaxViewAngleDeg);
}

} // namespace wvc
