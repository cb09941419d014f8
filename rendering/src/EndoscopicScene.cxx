#include "wvc/rendering/EndoscopicScene.h"

#include "RenderCleansing.h"

#include "wvc/core/Error.h"
#include "wvc/rendering/ColonTransferFunction.h"
#include "wvc/rendering/DistanceFieldRayCastMapper.h"
#include "wvc/rendering/NavigationMarkColors.h"
#include "wvc/rendering/WallSmoothing.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>

namespace wvc {

namespace {

constexpr double kStepFraction = 0.5; ///< sample distance / smallest voxel edge, both mappers

std::vector<CenterlinePoint> checkedPath(const Study& study) {
    if (!study.ct)
        throw InputError("endoscopic view: the study has no CT volume");
    if (study.path.empty())
        throw InputError("endoscopic view: the study has no camera positions");
    return study.path;
}

/// VTK's stock GPU mapper with a fixed sample distance (setWallSmoothing sets its input and
/// that distance).
vtkSmartPointer<vtkVolumeMapper> makeStockMapper() {
    auto mapper = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
    mapper->AutoAdjustSampleDistancesOff();
    mapper->LockSampleDistanceToInputSpacingOff();
    mapper->UseJitteringOff();
    return mapper;
}

vtkSmartPointer<vtkActor> makeCenterlineActor(vtkPolyData* line) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    if (line)
        mapper->SetInputData(line);
    mapper->ScalarVisibilityOff(); // the path's radius array must not colour it
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    constexpr OverlayColor c = NavigationMarkColors::kCenterline;
    actor->GetProperty()->SetColor(NavigationMarkColors::unit(c.r), NavigationMarkColors::unit(c.g),
                                   NavigationMarkColors::unit(c.b));
    actor->GetProperty()->SetLineWidth(3.0);
    actor->GetProperty()->LightingOff();
    actor->SetVisibility(false);
    return actor;
}

/// The distance field's voxels when it is one unsigned char per voxel on the CT's grid.
const std::uint8_t* distanceOnGrid(vtkImageData* ct, vtkImageData* distance) {
    if (!distance || distance->GetScalarType() != VTK_UNSIGNED_CHAR ||
        distance->GetNumberOfScalarComponents() != 1)
        return nullptr;
    int a[3], b[3];
    ct->GetDimensions(a);
    distance->GetDimensions(b);
    if (!std::equal(a, a + 3, b))
        return nullptr;
    return static_cast<const std::uint8_t*>(distance->GetScalarPointer());
}

} // namespace

vtkSmartPointer<vtkImageData> EndoscopicScene::smoothedCt(vtkImageData* displayCt,
                                                          vtkImageData* distance,
                                                          WallSmoothingPreset preset) {
    if (preset == WallSmoothingPreset::Off || displayCt->GetScalarType() != VTK_SHORT ||
        displayCt->GetNumberOfScalarComponents() != 1)
        return displayCt;
    auto smoothed = vtkSmartPointer<vtkImageData>::New();
    smoothed->DeepCopy(displayCt);
    int dims[3];
    smoothed->GetDimensions(dims);
    WallSmoothing::apply(
        static_cast<std::int16_t*>(smoothed->GetScalarPointer()), {dims[0], dims[1], dims[2]},
        {smoothed->GetSpacing()[0], smoothed->GetSpacing()[1], smoothed->GetSpacing()[2]}, preset,
        distanceOnGrid(displayCt, distance));
    return smoothed;
}

EndoscopicScene::EndoscopicScene(const Study& study, MapperKind kind, WallSmoothingPreset smoothing)
    : kind_(kind), camera_(checkedPath(study)), distance_(study.distance) {
    displayCt_ = RenderCleansing::displayCt(study);
    if (kind == MapperKind::Wvc) {
        wvcMapper_ = vtkSmartPointer<DistanceFieldRayCastMapper>::New();
        wvcMapper_->SetDistanceField(study.distance);
        mapper_ = wvcMapper_;
    } else {
        mapper_ = makeStockMapper();
    }
    setWallSmoothing(smoothing);
    volume_ = vtkSmartPointer<vtkVolume>::New();
    volume_->SetMapper(mapper_);
    volume_->SetProperty(ColonTransferFunction::makeProperty());
    centerline_ = makeCenterlineActor(study.centerline);

    renderer_ = vtkSmartPointer<vtkRenderer>::New();
    renderer_->SetBackground(0.0, 0.0, 0.0);
    renderer_->AddVolume(volume_);
    renderer_->AddActor(centerline_);
    setNavigation(NavigationState{});
}

EndoscopicScene::~EndoscopicScene() = default;

vtkRenderer* EndoscopicScene::renderer() const {
    return renderer_;
}

vtkVolume* EndoscopicScene::volume() const {
    return volume_;
}

CameraPose EndoscopicScene::pose(const NavigationState& state) const {
    return camera_.pose(state);
}

void EndoscopicScene::setPose(const CameraPose& p) {
    vtkCamera* camera = renderer_->GetActiveCamera();
    camera->SetPosition(p.eye.x, p.eye.y, p.eye.z);
    camera->SetFocalPoint(p.focal.x, p.focal.y, p.focal.z);
    camera->SetViewUp(p.up.x, p.up.y, p.up.z);
    camera->SetViewAngle(p.viewAngleDeg);
    camera->SetClippingRange(p.nearMm, p.farMm);
}

void EndoscopicScene::setNavigation(const NavigationState& state) {
    setPose(pose(state));
}

void EndoscopicScene::setSkipping(bool on) {
    if (wvcMapper_)
        wvcMapper_->SetSkipping(on);
}

void EndoscopicScene::setWallSmoothing(WallSmoothingPreset preset) {
    if (mapper_->GetInput() && preset == smoothing_)
        return;
    smoothing_ = preset;
    vtkSmartPointer<vtkImageData> ct = smoothedCt(displayCt_, distance_, preset);
    mapper_->SetInputData(ct);
    // The filtered wall's edge is wider: a step as much longer keeps the samples per edge
    // (none where smoothedCt left the CT as it is).
    const double* s = ct->GetSpacing();
    const WallSmoothingPreset rendered = ct == displayCt_ ? WallSmoothingPreset::Off : preset;
    const double scale = wallSmoothingKernel(rendered).stepScale({s[0], s[1], s[2]});
    if (wvcMapper_)
        wvcMapper_->SetStepFraction(kStepFraction * scale);
    else if (auto* stock = vtkGPUVolumeRayCastMapper::SafeDownCast(mapper_))
        stock->SetSampleDistance(kStepFraction * scale * std::min({s[0], s[1], s[2]}));
}

vtkImageData* EndoscopicScene::renderedCt() const {
    return vtkImageData::SafeDownCast(mapper_->GetInput());
}

void EndoscopicScene::setCenterlineVisible(bool on) {
    centerline_->SetVisibility(on);
}

} // namespace wvc
