#pragma once
/// @file OverviewScene.h
/// @brief The colon surface overview (paper Fig. 3g): colon.vtp seen from outside, shaded,
/// opaque by default. The default camera is the anterior view (patient facing the viewer,
/// superior up); NavigationState's orbit (azimuth about the superior axis, elevation) and
/// dolly factor move it. The centerline and the camera marker are vector overlays: the scene
/// projects them to pixels; drawing them as polydata too is optional (workstation).

#include "wvc/core/NavigationState.h"
#include "wvc/rendering/PatientAxes.h"
#include "wvc/study/Study.h"

#include <vtkSmartPointer.h>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <vector>

#include <chrono>
#include <cstdint>

class vtkActor;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;
class vtkSphereSource;

namespace wvc {

class StudyReading;

/// @brief Renderer, actors and camera of the surface overview; projects centerline and camera
/// position to viewport pixels for the overlays.
class OverviewScene {
public:
    /// Keeps a reference to `study`, which must outlive it. Throws InputError without a
    /// surface.
    explicit OverviewScene(const Study& study);
    ~OverviewScene();
    OverviewScene(const OverviewScene&) = delete;
    OverviewScene& operator=(const OverviewScene&) = delete;

    /// The renderer to add to a render window (background, surface, optional polydata).
    vtkRenderer* renderer() const;
    /// Aims the camera (orbit, zoom) and moves the camera marker to the state's position.
    void setNavigation(const NavigationState& state);
    /// Surface opacity, 1 = opaque (default); below 1 the centerline inside shows through.
    void setOpacity(double opacity);
    /// Also draw the centerline and the camera marker as polydata (off by default; overlays
    /// are vectors, not burnt into the image).
    void setPolydataOverlaysVisible(bool visible);

    /// Paints the wall `reading` has not seen in NavigationMarkColors::kUnseenWall (each
    /// surface vertex takes the mark of the nearest surface element), the rest in the
    /// surface colour. Repaints only when the marks changed and at least `minIntervalS`
    /// passed since the last paint. True when it repainted.
    bool paintUnseen(const StudyReading& reading, double minIntervalS = 0.0);
    /// Back to the plain surface colour.
    void clearUnseenPainting();

    /// A world point in pixels of a `width` x `height` viewport showing this renderer:
    /// origin top-left, y down, pixel centres at +0.5. Uses the current camera.
    glm::dvec2 project(const glm::dvec3& worldMm, int width, int height) const;
    /// All centerline camera positions, projected as above.
    std::vector<glm::dvec2> projectCenterline(int width, int height) const;
    /// Shows what preparation left out (dropped regions, orange) and its bridges across
    /// non-lumen (red) beside the colon (off by default: the workstation's corrections).
    void setCorrectionOverlaysVisible(bool visible);
    /// The surface point (colon or dropped region) under pixel (x, y) of a `width` x `height`
    /// viewport (y down); false when the pixel shows background.
    bool pick(double x, double y, int width, int height, glm::dvec3& worldMm) const;
    /// The current camera position (set by setNavigation), in world mm.
    glm::dvec3 cameraPositionMm() const { return markerMm_; }

private:
    void buildSurface();
    void buildPolydataOverlays();
    void mapVerticesToElements(const StudyReading& reading);

    const Study& study_;
    PatientAxes axes_;
    glm::dvec3 centre_{0.0};
    double radius_ = 1.0;
    glm::dvec3 markerMm_{0.0};
    vtkSmartPointer<vtkRenderer> renderer_;
    vtkSmartPointer<vtkActor> surface_;
    vtkSmartPointer<vtkPolyData> surfaceData_; ///< the mapper's input (its own point data)
    vtkSmartPointer<vtkPolyDataMapper> surfaceMapper_;
    std::vector<int> vertexElement_; ///< per surface vertex: nearest surface element or -1
    const StudyReading* paintedReading_ = nullptr;
    std::uint64_t paintedGeneration_ = 0;
    std::chrono::steady_clock::time_point paintedAt_{};
    vtkSmartPointer<vtkActor> centerline_;
    vtkSmartPointer<vtkActor> marker_;
    vtkSmartPointer<vtkActor> dropped_; ///< built when first shown
    vtkSmartPointer<vtkActor> bridges_;
    bool correctionActorsBuilt_ = false;
    vtkSmartPointer<vtkSphereSource> markerSource_;
};

} // namespace wvc
