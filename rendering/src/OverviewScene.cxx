#include "wvc/rendering/OverviewScene.h"

#include "wvc/core/Error.h"
#include "wvc/reading/StudyReading.h"
#include "wvc/rendering/NavigationMarkColors.h"

#include "RegionSurfaces.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace wvc {

namespace {
constexpr double kViewAngleDeg = 30.0;
constexpr double kPi = 3.14159265358979323846;
constexpr double kSurfaceColor[3] = {0.92, 0.62, 0.52}; // flesh pink, like a colon cast
constexpr double kBackground[3] = {0.0, 0.0, 0.0};

glm::dvec3 pathPoint(const Study& s, size_t i) {
    const auto& p = s.path[i].xyzMm;
    return {p[0], p[1], p[2]};
}
} // namespace

OverviewScene::OverviewScene(const Study& study)
    : study_(study), axes_(PatientAxes::fromStudy(study.info)),
      renderer_(vtkSmartPointer<vtkRenderer>::New()) {
    if (!study.surface || study.surface->GetNumberOfCells() == 0)
        throw InputError("overview: the study has no colon surface");
    renderer_->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
    renderer_->GetActiveCamera()->SetViewAngle(kViewAngleDeg);
    buildSurface();
    buildPolydataOverlays();
    setNavigation(NavigationState{});
}

OverviewScene::~OverviewScene() = default;

vtkRenderer* OverviewScene::renderer() const {
    return renderer_;
}

void OverviewScene::setCorrectionOverlaysVisible(bool visible) {
    if (visible && !correctionActorsBuilt_) {
        correctionActorsBuilt_ = true;
        dropped_ = RegionSurfaces::dropped(study_);
        bridges_ = RegionSurfaces::bridges(study_);
        for (vtkActor* actor : {dropped_.Get(), bridges_.Get()})
            if (actor)
                renderer_->AddActor(actor);
    }
    for (vtkActor* actor : {dropped_.Get(), bridges_.Get()})
        if (actor)
            actor->SetVisibility(visible);
}

bool OverviewScene::pick(double x, double y, int width, int height, glm::dvec3& worldMm) const {
    if (width <= 0 || height <= 0)
        return false;
    vtkNew<vtkCellPicker> picker;
    picker->SetTolerance(0.002);
    // Display coordinates: the viewport's own, y up.
    const int* size = renderer_->GetSize();
    const double sx = size[0] > 0 ? double(size[0]) / width : 1.0;
    const double sy = size[1] > 0 ? double(size[1]) / height : 1.0;
    if (!picker->Pick(x * sx, (height - y) * sy, 0.0, renderer_))
        return false;
    const double* p = picker->GetPickPosition();
    worldMm = {p[0], p[1], p[2]};
    return true;
}

void OverviewScene::buildSurface() {
    surfaceMapper_ = vtkSmartPointer<vtkPolyDataMapper>::New();
    // Its own copy (sharing points and cells): the unseen colours must not reach the study.
    surfaceData_ = vtkSmartPointer<vtkPolyData>::New();
    if (study_.surface->GetPointData()->GetNormals()) {
        surfaceData_->ShallowCopy(study_.surface);
    } else {
        vtkNew<vtkPolyDataNormals> normals;
        normals->SetInputData(study_.surface);
        normals->SplittingOff();
        normals->ConsistencyOn();
        normals->Update();
        surfaceData_->ShallowCopy(normals->GetOutput());
    }
    surfaceMapper_->SetInputData(surfaceData_);
    surfaceMapper_->ScalarVisibilityOff();
    surface_ = vtkSmartPointer<vtkActor>::New();
    surface_->SetMapper(surfaceMapper_);
    vtkProperty* prop = surface_->GetProperty();
    prop->SetColor(kSurfaceColor[0], kSurfaceColor[1], kSurfaceColor[2]);
    prop->SetAmbient(0.15);
    prop->SetDiffuse(0.8);
    prop->SetSpecular(0.25);
    prop->SetSpecularPower(20.0);
    renderer_->AddActor(surface_);
    double b[6];
    study_.surface->GetBounds(b);
    centre_ = {0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])};
    radius_ = std::max(1.0, 0.5 * glm::length(glm::dvec3{b[1] - b[0], b[3] - b[2], b[5] - b[4]}));
}

void OverviewScene::buildPolydataOverlays() {
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> line;
    line->InsertNextCell(static_cast<vtkIdType>(study_.path.size()));
    for (size_t i = 0; i < study_.path.size(); ++i) {
        const glm::dvec3 p = pathPoint(study_, i);
        line->InsertCellPoint(pts->InsertNextPoint(p.x, p.y, p.z));
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(pts);
    poly->SetLines(line);
    vtkNew<vtkPolyDataMapper> lineMapper;
    lineMapper->SetInputData(poly);
    centerline_ = vtkSmartPointer<vtkActor>::New();
    centerline_->SetMapper(lineMapper);
    constexpr OverlayColor path = NavigationMarkColors::kCenterline;
    centerline_->GetProperty()->SetColor(NavigationMarkColors::unit(path.r),
                                         NavigationMarkColors::unit(path.g),
                                         NavigationMarkColors::unit(path.b));
    centerline_->GetProperty()->SetLineWidth(2.0);
    centerline_->GetProperty()->LightingOff();
    markerSource_ = vtkSmartPointer<vtkSphereSource>::New();
    markerSource_->SetRadius(
        std::max(1.5, radius_ / 25.0)); // about the lumen: shows through the wall
    vtkNew<vtkPolyDataMapper> markerMapper;
    markerMapper->SetInputConnection(markerSource_->GetOutputPort());
    marker_ = vtkSmartPointer<vtkActor>::New();
    marker_->SetMapper(markerMapper);
    constexpr OverlayColor cam = NavigationMarkColors::kOverviewCamera;
    marker_->GetProperty()->SetColor(NavigationMarkColors::unit(cam.r),
                                     NavigationMarkColors::unit(cam.g),
                                     NavigationMarkColors::unit(cam.b));
    centerline_->VisibilityOff();
    marker_->VisibilityOff();
    renderer_->AddActor(centerline_);
    renderer_->AddActor(marker_);
}

void OverviewScene::setNavigation(const NavigationState& state) {
    if (!study_.path.empty()) {
        const size_t i = static_cast<size_t>(
            std::clamp<int>(state.cameraIndex, 0, static_cast<int>(study_.path.size()) - 1));
        markerMm_ = pathPoint(study_, i);
        markerSource_->SetCenter(markerMm_.x, markerMm_.y, markerMm_.z);
    }
    const double zoom = std::clamp(static_cast<double>(state.overviewZoom), 0.05, 100.0);
    const double distance =
        radius_ / std::sin(0.5 * kViewAngleDeg * kPi / 180.0) / zoom; // sphere fills the view
    // Anterior view: the viewer stands in front of the patient, looking posterior.
    const glm::dvec3 eye = centre_ + distance * axes_.anterior();
    vtkCamera* cam = renderer_->GetActiveCamera();
    cam->SetFocalPoint(centre_.x, centre_.y, centre_.z);
    cam->SetPosition(eye.x, eye.y, eye.z);
    cam->SetViewUp(axes_.superior.x, axes_.superior.y, axes_.superior.z);
    cam->Azimuth(state.orbitAzimuthDeg);
    cam->Elevation(state.orbitElevationDeg);
    cam->OrthogonalizeViewUp();
    cam->SetClippingRange(std::max(0.1, distance - 1.5 * radius_), distance + 1.5 * radius_);
}

void OverviewScene::mapVerticesToElements(const StudyReading& reading) {
    const vtkIdType n = surfaceData_->GetNumberOfPoints();
    vertexElement_.assign(static_cast<std::size_t>(n), -1);
    for (vtkIdType v = 0; v < n; ++v) {
        double p[3];
        surfaceData_->GetPoint(v, p);
        vertexElement_[static_cast<std::size_t>(v)] =
            reading.elements().nearestElement(glm::dvec3(p[0], p[1], p[2]));
    }
    paintedReading_ = &reading;
}

bool OverviewScene::paintUnseen(const StudyReading& reading, double minIntervalS) {
    const auto now = std::chrono::steady_clock::now();
    const std::uint64_t generation = reading.generation();
    const bool same = paintedReading_ == &reading && surfaceMapper_->GetScalarVisibility();
    if (same && (generation == paintedGeneration_ ||
                 std::chrono::duration<double>(now - paintedAt_).count() < minIntervalS))
        return false;
    if (paintedReading_ != &reading)
        mapVerticesToElements(reading);
    const std::vector<bool> unseen = reading.unseen(vertexElement_);
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetName("wvc_unseen");
    colours->SetNumberOfComponents(3);
    colours->SetNumberOfTuples(static_cast<vtkIdType>(unseen.size()));
    constexpr OverlayColor u = NavigationMarkColors::kUnseenWall;
    const unsigned char plain[3] = {static_cast<unsigned char>(kSurfaceColor[0] * 255.0 + 0.5),
                                    static_cast<unsigned char>(kSurfaceColor[1] * 255.0 + 0.5),
                                    static_cast<unsigned char>(kSurfaceColor[2] * 255.0 + 0.5)};
    const unsigned char marked[3] = {u.r, u.g, u.b};
    for (std::size_t v = 0; v < unseen.size(); ++v)
        colours->SetTypedTuple(static_cast<vtkIdType>(v), unseen[v] ? marked : plain);
    surfaceData_->GetPointData()->AddArray(colours);
    surfaceMapper_->SetScalarModeToUsePointFieldData();
    surfaceMapper_->SelectColorArray("wvc_unseen");
    surfaceMapper_->SetColorModeToDirectScalars();
    surfaceMapper_->ScalarVisibilityOn();
    surfaceData_->Modified();
    paintedGeneration_ = generation;
    paintedAt_ = now;
    return true;
}

void OverviewScene::clearUnseenPainting() {
    surfaceMapper_->ScalarVisibilityOff();
    paintedReading_ = nullptr;
    vertexElement_.clear();
}

void OverviewScene::setOpacity(double opacity) {
    surface_->GetProperty()->SetOpacity(std::clamp(opacity, 0.0, 1.0));
}

void OverviewScene::setPolydataOverlaysVisible(bool visible) {
    centerline_->SetVisibility(visible);
    marker_->SetVisibility(visible);
}

glm::dvec2 OverviewScene::project(const glm::dvec3& p, int width, int height) const {
    vtkCamera* cam = renderer_->GetActiveCamera();
    const double aspect = static_cast<double>(width) / std::max(1, height);
    vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0);
    const double in[4] = {p.x, p.y, p.z, 1.0};
    double out[4];
    m->MultiplyPoint(in, out);
    const double w = std::abs(out[3]) > 1e-12 ? out[3] : 1e-12;
    const double ndcX = out[0] / w, ndcY = out[1] / w;
    return {(ndcX + 1.0) * 0.5 * width, (1.0 - ndcY) * 0.5 * height};
}

std::vector<glm::dvec2> OverviewScene::projectCenterline(int width, int height) const {
    std::vector<glm::dvec2> out;
    out.reserve(study_.path.size());
    for (size_t i = 0; i < study_.path.size(); ++i)
        out.push_back(project(pathPoint(study_, i), width, height));
    return out;
}

} // namespace wvc
