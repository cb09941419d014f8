#pragma once
/// @file EndoscopicScene.h
/// @brief The endoscopic view: CT volume through the distance-field mapper (or VTK's stock GPU
/// mapper for comparison) plus the centerline polyline, in one vtkRenderer.

#include "wvc/core/NavigationState.h"
#include "wvc/rendering/EndoscopicCamera.h"
#include "wvc/rendering/WallSmoothing.h"
#include "wvc/study/Study.h"

#include <vtkSmartPointer.h>

class vtkActor;
class vtkImageData;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;

namespace wvc {

class DistanceFieldRayCastMapper;

/// @brief The endoscopic view: the study's CT volume through the distance-field mapper (or
/// VTK's stock GPU mapper for comparison), plus the centerline polyline, in one vtkRenderer.
///
/// Both mappers render the same display CT (tagged fluid inside the lumen turned into air, so
/// the wall beneath it shows) with ColonTransferFunction's property and the same sample
/// distance (half the smallest voxel edge). The renderer has a black background and VTK's automatic
/// headlight. What both render as the wall is that display CT filtered with a WallSmoothing
/// preset (Standard by default), computed once here and again when the preset changes; the
/// study's CT itself is never changed (slices, HU read-outs and measurement use it).
class EndoscopicScene {
public:
    enum class MapperKind { Wvc, VtkStock };

    /// Throws InputError when the study has no CT or no camera positions.
    explicit EndoscopicScene(const Study& study, MapperKind kind = MapperKind::Wvc,
                             WallSmoothingPreset smoothing = WallSmoothingPreset::Standard);
    ~EndoscopicScene();
    EndoscopicScene(const EndoscopicScene&) = delete;
    EndoscopicScene& operator=(const EndoscopicScene&) = delete;

    vtkRenderer* renderer() const;                    ///< add it to any vtkRenderWindow
    void setNavigation(const NavigationState& state); ///< places the renderer's camera
    void setSkipping(bool on);                        ///< Wvc mapper only
    /// Filters the display CT again with `preset` (nothing when it is the current one).
    void setWallSmoothing(WallSmoothingPreset preset);
    WallSmoothingPreset wallSmoothing() const { return smoothing_; }
    /// What the mapper renders: the display CT, filtered unless the preset is Off (tests).
    vtkImageData* renderedCt() const;
    /// `displayCt` filtered with `preset` into a new image (lumen voxels clamped where
    /// `distance`, which may be null, lies on the same grid); `displayCt` itself for Off.
    static vtkSmartPointer<vtkImageData> smoothedCt(vtkImageData* displayCt, vtkImageData* distance,
                                                    WallSmoothingPreset preset);
    /// Polydata centerline in the same renderer (default off: the composer draws it as an
    /// overlay vector).
    void setCenterlineVisible(bool on);
    CameraPose pose(const NavigationState& state) const;
    /// EndoscopicCamera::aimAt: `from` at camera `index`, turned to face `targetMm`.
    NavigationState aimAt(const NavigationState& from, int index,
                          const glm::dvec3& targetMm) const {
        return camera_.aimAt(from, index, targetMm);
    }

    MapperKind mapperKind() const { return kind_; }
    vtkVolume* volume() const; ///< for tests and benchmarks
    /// Places the camera at an explicit pose (tests).
    void setPose(const CameraPose& pose);

private:
    MapperKind kind_;
    EndoscopicCamera camera_;
    WallSmoothingPreset smoothing_ = WallSmoothingPreset::Off;
    vtkSmartPointer<vtkImageData> displayCt_; ///< cleansed, unfiltered
    vtkSmartPointer<vtkImageData> distance_;
    vtkSmartPointer<vtkRenderer> renderer_;
    vtkSmartPointer<vtkVolume> volume_;
    vtkSmartPointer<vtkVolumeMapper> mapper_;
    vtkSmartPointer<DistanceFieldRayCastMapper> wvcMapper_; ///< null for VtkStock
    vtkSmartPointer<vtkActor> centerline_;
};

} // namespace wvc
