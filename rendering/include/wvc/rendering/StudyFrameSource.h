#pragma once
/// @file StudyFrameSource.h
/// @brief The frame composer (paper Fig. 3a, section 3): renders the six views of a study for
/// a navigation state into one composed image plus a separate list of vector overlays.

#include "wvc/core/FrameSource.h"
#include "wvc/rendering/EndoscopicScene.h"
#include "wvc/rendering/SceneMarks.h"
#include "wvc/rendering/SliceViews.h"

#include <memory>
#include <optional>
#include <vector>

namespace wvc {

class OverviewScene;
class StudyReading;
struct MissedRegion;
class ViewCanvas;

/// @brief Implements wvc::FrameSource for a study: the endoscopic view (EndoscopicScene), the
/// cross-sectional, axial, coronal and sagittal slices (SliceViews) and the surface overview
/// (OverviewScene), composed by FrameLayout; the image carries no overlay.
///
/// Overlays, in frame pixels, each clipped to its tile: the visible parts of the centerline in
/// the endoscopic view (points ahead of the camera whose depth is not behind the z-buffer the
/// mapper wrote, i.e. not hidden by the wall or a fold) and in the overview, a cross marker at
/// the camera position in each slice and a dot marker in the overview.
///
/// The endoscopic and overview renderers share one offscreen render window (ViewCanvas), each
/// on its tile as a viewport, so one OpenGL context and one copy of the volumes serve both
/// frame sizes and single views. Create and call it on the thread that owns that context.
///
/// With a reading (setReading), every endoscopic tile it renders marks the wall it shows
/// (ReadingMarker, from the same depth buffer as the centerline). Its overview paints the
/// unseen wall only when asked (setOverviewPaintsUnseen: wvc-review's picture), so that the
/// composed frames of handhelds and wvc-render do not depend on the reading.
class StudyFrameSource : public FrameSource {
public:
    using MapperKind = EndoscopicScene::MapperKind;

    /// Keeps a reference to `study`, which must outlive it. Throws InputError when the study
    /// lacks a CT, surface or camera positions.
    /// `smoothing`: the endoscopic view's wall smoothing (EndoscopicScene); later through
    /// endoscopic().setWallSmoothing().
    explicit StudyFrameSource(const Study& study, MapperKind mapper = MapperKind::Wvc,
                              WallSmoothingPreset smoothing = WallSmoothingPreset::Standard);
    ~StudyFrameSource() override;
    StudyFrameSource(const StudyFrameSource&) = delete;
    StudyFrameSource& operator=(const StudyFrameSource&) = delete;

    int cameraCount() const override;
    std::vector<bool> cameraStops() const override; ///< camerasInsideLumen(study)
    ComposedFrame render(const NavigationState& state, FrameSize size, ViewType mainView) override;
    std::optional<ReadingSummary> readingSummary() const override;
    std::optional<NavigationState> missedRegionView(const NavigationState& from) override;
    /// The view from `region`'s viewpoint turned to face its aim point (the centre, or the
    /// point StudyReading::aimed planned; EndoscopicCamera::aimAt);
    /// nothing when it has no viewpoint.
    std::optional<NavigationState> regionView(const NavigationState& from,
                                              const MissedRegion& region) const;

    /// The reading its frames count towards (nullptr: none, the default). Not owned; it
    /// must outlive this source or be detached first.
    void setReading(StudyReading* reading);
    StudyReading* reading() const { return reading_; }
    /// The overview tile paints the reading's unseen wall (off by default).
    void setOverviewPaintsUnseen(bool on);

    /// One view alone as a `width` x `height` image (snapshots); overlays in its pixels.
    ComposedFrame renderView(const NavigationState& state, ViewType view, int width, int height);

    /// Finding markers and rulers drawn as overlay vectors in every view of every frame
    /// (MarkOverlays); the focus point is not drawn here (each viewer has its own slices).
    void setMarks(const SceneMarks& marks);
    const SceneMarks& marks() const { return marks_; }
    /// The wall point under `pixel` (tile pixels, y down) of the endoscopic view for `state`
    /// rendered at `width` x `height`: the depth the mapper wrote there (its first opaque
    /// sample) unprojected, then moved along the ray to where the study's CT crosses half way
    /// from the gas before it to the tissue behind it (within 4 mm before, 3 mm after); for
    /// VTK's stock mapper, the first non-lumen voxel along the ray.
    /// Nothing where the ray meets no wall before the far plane.
    std::optional<glm::dvec3> pickWall(const NavigationState& state, int width, int height,
                                       const glm::dvec2& pixel);
    /// An axial, coronal or sagittal slice centred on `centreMm` (SliceViews::planeThrough)
    /// with the marks and the focus crosshair as overlays, `side` x `side` (reports).
    ComposedFrame renderSliceThrough(SliceKind kind, const glm::dvec3& centreMm, double fovMm,
                                     int side, const SceneMarks& marks);

    /// Distance-field skipping of the endoscopic mapper (on by default).
    void setSkipping(bool on);
    /// Window/level of the four slices (colon W1500/L-600 by default).
    void setSlicePreset(WindowLevelPreset preset);

    /// Sampling plane of a slice view for `state` at `width` x `height` (tests, workstation).
    SlicePlane slicePlane(ViewType view, const NavigationState& state, int width, int height) const;
    EndoscopicScene& endoscopic() { return *endoscopic_; }
    OverviewScene& overview() { return *overview_; }
    SliceViews& slices() { return slices_; }

private:
    struct Tile {
        ViewType view;
        OverlayClip rect;
    };
    ComposedFrame renderTiles(const NavigationState& state, int width, int height,
                              const std::vector<Tile>& tiles);
    void renderSceneTiles(const NavigationState& state, const std::vector<Tile>& tiles,
                          ComposedFrame& frame);
    void addEndoscopicCenterline(const Tile& tile, const std::vector<float>& depths,
                                 ComposedFrame& frame);
    void addOverviewOverlays(const Tile& tile, ComposedFrame& frame) const;
    void addSliceMarker(const SlicePlane& plane, const glm::dvec3& cameraMm, const Tile& tile,
                        ComposedFrame& frame) const;
    void addEndoscopicMarks(const Tile& tile, ComposedFrame& frame);
    void addOverviewMarks(const Tile& tile, ComposedFrame& frame) const;

    const Study& study_;
    EndoscopicCamera camera_;
    SliceViews slices_;
    std::unique_ptr<EndoscopicScene> endoscopic_;
    std::unique_ptr<OverviewScene> overview_;
    std::unique_ptr<ViewCanvas> canvas_;
    SceneMarks marks_;
    StudyReading* reading_ = nullptr;
    bool paintUnseen_ = false;
};

} // namespace wvc
