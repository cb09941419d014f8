/// @file RegionSurfaces.cxx
/// @brief Iso-surface of the dropped regions' voxels; bridges as polylines.

#include "RegionSurfaces.h"

#include <vtkCellArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include <cstdint>

namespace wvc {

namespace {
constexpr double kDroppedColor[3] = {1.0, 0.55, 0.1};
constexpr double kBridgeColor[3] = {0.95, 0.1, 0.1};
} // namespace

vtkSmartPointer<vtkActor> RegionSurfaces::dropped(const Study& study) {
    if (!study.regions || study.regions->GetScalarType() != VTK_UNSIGNED_SHORT)
        return nullptr;
    std::vector<std::uint8_t> isDropped(65536, 0);
    bool any = false;
    for (const StudyRegion& r : study.info.regions)
        if (!r.kept && r.id > 0 && r.id < 65536)
            isDropped[size_t(r.id)] = 1, any = true;
    if (!any)
        return nullptr;
    vtkNew<vtkImageData> mask;
    mask->SetExtent(study.regions->GetExtent());
    mask->SetSpacing(study.regions->GetSpacing());
    mask->SetOrigin(study.regions->GetOrigin());
    mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    const auto* ids = static_cast<const std::uint16_t*>(study.regions->GetScalarPointer());
    auto* out = static_cast<std::uint8_t*>(mask->GetScalarPointer());
    const vtkIdType n = mask->GetNumberOfPoints();
    for (vtkIdType v = 0; v < n; ++v)
        out[v] = isDropped[ids[v]] ? 255 : 0;
    vtkNew<vtkFlyingEdges3D> iso;
    iso->SetInputData(mask);
    iso->SetValue(0, 127.5);
    iso->ComputeNormalsOn();
    iso->Update();
    if (iso->GetOutput()->GetNumberOfCells() == 0)
        return nullptr;
    vtkNew<vtkPolyData> surface;
    surface->ShallowCopy(iso->GetOutput());
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(surface);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(kDroppedColor[0], kDroppedColor[1], kDroppedColor[2]);
    actor->GetProperty()->SetOpacity(0.55);
    return actor;
}

vtkSmartPointer<vtkActor> RegionSurfaces::bridges(const Study& study) {
    if (study.info.bridges.empty())
        return nullptr;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    for (const StudyBridge& b : study.info.bridges) {
        const vtkIdType a = points->InsertNextPoint(b.fromMm.data());
        const vtkIdType c = points->InsertNextPoint(b.toMm.data());
        const vtkIdType ids[2] = {a, c};
        lines->InsertNextCell(2, ids);
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetLines(lines);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(kBridgeColor[0], kBridgeColor[1], kBridgeColor[2]);
    actor->GetProperty()->SetLineWidth(4.0);
    actor->GetProperty()->SetLighting(false);
    return actor;
}

} // namespace wvc
