#pragma once
/// @file SceneMarks.h
/// @brief What a reader places in a study and every view draws: finding markers, rulers and
/// the focus point of 2D/3D correlation, and how they become overlay vectors (frame pixels)
/// in a slice or a perspective view. The same vectors go to handhelds, drawn with the
/// overlay kinds every client knows (circles, crosses, polylines), so older clients show them.

#include "wvc/core/Overlay.h"
#include "wvc/rendering/SliceViews.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <functional>
#include <optional>
#include <vector>

namespace wvc {

/// @brief A finding's marker: where, how large, its number.
struct SceneMark {
    glm::dvec3 positionMm{0.0};
    double radiusMm = 0.0; ///< half the finding's size; 0 when not measured
    int label = 0;         ///< the finding's id, drawn beside the marker (0: none)
    bool selected = false;
};

/// @brief A measurement between two wall points; `complete` is false while the second point
/// is still to be placed (only `aMm` counts then).
struct SceneRuler {
    glm::dvec3 aMm{0.0};
    glm::dvec3 bMm{0.0};
    bool complete = true;
    double lengthMm() const;
};

/// @brief Everything drawn over the views besides the navigation marks.
struct SceneMarks {
    std::vector<SceneMark> marks;
    std::vector<SceneRuler> rulers;
    std::optional<glm::dvec3> focusMm; ///< the 2D/3D correlation point (slices' crosshair)
    bool empty() const { return marks.empty() && rulers.empty() && !focusMm; }
};

/// @brief Colours of the reader's marks, apart from the navigation palette.
struct SceneMarkColors {
    static constexpr OverlayColor kFinding{255, 120, 40, 255};   ///< orange
    static constexpr OverlayColor kSelected{255, 40, 40, 255};   ///< red
    static constexpr OverlayColor kRuler{255, 255, 255, 255};    ///< white
    static constexpr OverlayColor kCrosshair{80, 255, 120, 230}; ///< green
};

/// @brief Turns SceneMarks into overlay items for one view's tile.
class MarkOverlays {
public:
    /// A slice: markers within their radius + kSliceToleranceMm of the plane (circles of
    /// their radius, at least kMinMarkerPx), rulers whose ends are near it, and the focus as
    /// a crosshair across the tile.
    static void addToSlice(const SceneMarks& marks, const SlicePlane& plane,
                           const OverlayClip& tile, OverlayList& out);

    /// Tile pixels (y down) of a world point, or nothing when it is behind the camera.
    using Projector = std::function<std::optional<glm::dvec2>(const glm::dvec3&)>;
    /// Whether a marker is not hidden by the wall (always true for the overview): a marker
    /// inside a polyp (at its centre) counts as visible when its surface is.
    using Visibility = std::function<bool(const SceneMark&)>;
    /// A perspective view (endoscopic or overview): visible markers as circles with their
    /// number, the focus as a green cross where it is visible, rulers as lines on top (a
    /// ruler is read, not hidden) with their length.
    static void addToView(const SceneMarks& marks, const Projector& project,
                          const Visibility& visible, const OverlayClip& tile, OverlayList& out);

    /// `text` (digits, '.', ' ' and "mm") as stroked polylines `heightPx` high, its top-left
    /// corner at (x, y): numbers on overlays that every client can draw.
    static void addText(const std::string& text, float x, float y, float heightPx,
                        OverlayColor color, const OverlayClip& clip, OverlayList& out);

    static constexpr double kSliceToleranceMm = 1.5;
    static constexpr float kMinMarkerPx = 5.0f;
};

} // namespace wvc
