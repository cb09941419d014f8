#pragma once
/// @file SliceViews.h
/// @brief The four slice views of paper section 2: axial, coronal and sagittal slices through
/// the camera position, and the cross-sectional slice perpendicular to the centerline there.
///
/// Orientation (the radiological convention; patient directions from StudyInfo::axesLps):
/// - axial: seen from the feet; image right = patient left, image up = anterior;
/// - coronal: seen from the front; image right = patient left, image up = superior;
/// - sagittal: seen from the patient's left; image right = posterior, image up = superior;
/// - cross: seen along the viewing direction (normal = centerline tangent turned towards the
///   endoscopic view direction), image up = the endoscopic camera's up, so it matches the
///   endoscopic view's orientation.
/// Axial, coronal and sagittal show the whole volume (square field of view covering its
/// in-plane extent, centred on it), so the camera marker moves; the cross section is
/// centred on the camera position with a fixed field of view.
///
/// Slices are produced directly as images (vtkImageReslice, linear interpolation, then
/// a grey vtkLookupTable spanning the window through vtkImageMapToColors), without an OpenGL
/// renderer: cheap and exact.

#include "wvc/core/RgbImage.h"
#include "wvc/rendering/PatientAxes.h"
#include "wvc/study/Study.h"

#include <vtkSmartPointer.h>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>

class vtkImageReslice;
class vtkImageMapToColors;
class vtkLookupTable;

namespace wvc {

/// @brief Which slice.
enum class SliceKind { Axial = 0, Coronal = 1, Sagittal = 2, Cross = 3 };

/// @brief Window/level presets: abdomen (soft tissue), colon (the lung window of 2D colon
/// reading: air against wall) and bone.
enum class WindowLevelPreset { Abdomen, Colon, Bone };

/// @brief Window width and centre in Hounsfield units.
struct WindowLevel {
    double window = 1500.0;
    double level = -600.0;
};
/// Abdomen W400/L40, colon (lung window) W1500/L-600, bone W2000/L500.
WindowLevel windowLevelOf(WindowLevelPreset preset);

/// @brief The sampling grid of one slice image: world position of the centre of the
/// bottom-left pixel, unit in-plane axes (image right, image up) and the pixel size.
struct SlicePlane {
    glm::dvec3 origin{0.0};
    glm::dvec3 xAxis{1, 0, 0};
    glm::dvec3 yAxis{0, 1, 0};
    double pixelMm = 1.0;
    int width = 0;
    int height = 0;

    glm::dvec3 normal() const; ///< xAxis x yAxis: points towards the viewer
    /// A world point in image pixel coordinates: origin top-left, y down, pixel centres at
    /// +0.5 (the convention of Overlay.h). Points off the plane are projected onto it.
    glm::dvec2 toPixel(const glm::dvec3& worldMm) const;
    /// The world point under image pixel coordinates (inverse of toPixel, on the plane).
    glm::dvec3 toWorld(const glm::dvec2& pixel) const;
};

/// @brief Renders the axial, coronal, sagittal and cross-sectional slices of a study's CT.
/// Keeps one reslice pipeline, re-aimed per slice; not thread-safe (one caller at a time).
class SliceViews {
public:
    /// Keeps a reference to `study`, which must outlive it. Throws InputError without a CT.
    explicit SliceViews(const Study& study);
    ~SliceViews();
    SliceViews(const SliceViews&) = delete;
    SliceViews& operator=(const SliceViews&) = delete;

    void setPreset(WindowLevelPreset preset);
    void setWindowLevel(const WindowLevel& wl);
    WindowLevel windowLevel() const { return windowLevel_; }
    /// Field of view of the cross-sectional slice (default 100 mm, clamped to the volume).
    void setCrossFieldOfViewMm(double mm);

    /// Plane of an axial, coronal or sagittal slice through `cameraMm`, `width` x `height`.
    SlicePlane orthogonalPlane(SliceKind kind, const glm::dvec3& cameraMm, int width,
                               int height) const;
    /// Plane of an axial, coronal or sagittal slice centred on `centreMm` with a square field
    /// of view of `fovMm` (clamped to the volume's largest extent): 2D/3D correlation.
    SlicePlane planeThrough(SliceKind kind, const glm::dvec3& centreMm, double fovMm, int width,
                            int height) const;
    /// Plane of the cross section at `cameraMm`, perpendicular to `tangent`, seen from the
    /// side `viewDirection` looks to, with image up along `up` (made orthogonal).
    SlicePlane crossPlane(const glm::dvec3& cameraMm, const glm::dvec3& tangent,
                          const glm::dvec3& viewDirection, const glm::dvec3& up, int width,
                          int height) const;

    /// Resamples the CT on `plane` (linear) and maps it through the window/level.
    RgbImage render(const SlicePlane& plane);

    const PatientAxes& patientAxes() const { return axes_; }

private:
    vtkImageReslice* resliceFor(const SlicePlane& plane);

    const Study& study_;
    PatientAxes axes_;
    WindowLevel windowLevel_;
    double crossFovMm_ = 100.0;
    glm::dvec3 boundsMin_{0.0}, boundsMax_{0.0};
    vtkSmartPointer<vtkImageReslice> reslice_;
    vtkSmartPointer<vtkLookupTable> greys_;
    vtkSmartPointer<vtkImageMapToColors> colors_;
};

/// Unit tangent of the centerline at camera `index`, pointing from the rectum towards the
/// cecum; central differences over about `spanMm` either side.
glm::dvec3 centerlineTangent(const Study& study, int index, double spanMm = 5.0);

} // namespace wvc
