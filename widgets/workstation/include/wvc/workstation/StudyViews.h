#pragma once
/// @file StudyViews.h
/// @brief The rendering objects of one open study on the workstation: the endoscopic scene,
/// the overview scene and the slice resampler, aimed together at one navigation state.

#include "wvc/core/NavigationState.h"
#include "wvc/rendering/EndoscopicScene.h"
#include "wvc/rendering/OverviewScene.h"
#include "wvc/rendering/SliceViews.h"
#include "wvc/study/Study.h"

#include <QImage>
#include <QPointF>

#include <memory>
#include <optional>

namespace wvc {

/// @brief Holds the study and its scenes; must live on the UI thread (OpenGL).
class StudyViews {
public:
    explicit StudyViews(std::shared_ptr<const Study> study);

    const Study& study() const { return *study_; }
    std::shared_ptr<const Study> sharedStudy() const { return study_; }
    EndoscopicScene& endoscopic() { return endoscopic_; }
    OverviewScene& overview() { return overview_; }
    SliceViews& slices() { return slices_; }

    /// Aims the endoscopic and overview cameras at `state`.
    void apply(const NavigationState& state);
    /// The slice of `kind` for `state`, `side` x `side` pixels, and the camera marker in it.
    QImage renderSlice(SliceKind kind, const NavigationState& state, int side, QPointF& marker);
    /// The plane renderSlice used last for `kind` (for clicks).
    const SlicePlane& lastPlane(SliceKind kind) const { return planes_[static_cast<int>(kind)]; }
    /// The centerline camera index nearest to a world point.
    int nearestCamera(const glm::dvec3& worldMm) const;
    /// The 2D/3D correlation point: axial, coronal and sagittal slices centre on it (with a
    /// kFocusFovMm field of view) instead of following the camera; none to follow it again.
    void setFocus(std::optional<glm::dvec3> pointMm) { focus_ = pointMm; }
    std::optional<glm::dvec3> focus() const { return focus_; }
    /// Scrolls a slice by `mm` along its normal (towards the viewer), from where it would be.
    void setSliceOffset(SliceKind kind, double mm) { offsets_[static_cast<int>(kind)] = mm; }
    double sliceOffset(SliceKind kind) const { return offsets_[static_cast<int>(kind)]; }
    static constexpr double kFocusFovMm = 160.0;

private:
    std::shared_ptr<const Study> study_;
    EndoscopicScene endoscopic_;
    OverviewScene overview_;
    SliceViews slices_;
    SlicePlane planes_[4];
    std::optional<glm::dvec3> focus_;
    double offsets_[4] = {0, 0, 0, 0};
};

} // namespace wvc
