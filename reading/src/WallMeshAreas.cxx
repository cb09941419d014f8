#include "WallMeshAreas.h"

#include <vtkCellArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkImageGaussianSmooth.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <glm/geometric.hpp>

#include <algorithm>

namespace wvc {

namespace {

/// Gaussian blur of the mask before contouring, in voxels: the iso-surface of a raw binary
/// mask is a chamfered staircase about 8 % larger than the wall; blurred by 0.7 voxel it is
/// within about 1 % on spheres of 14 mm and slanted planes (tests/reading), and a fold one
/// voxel thick still shows both its faces (more blur would melt it away).
constexpr double kBlurVoxels = 0.7;
constexpr int kMargin = 4; ///< voxels kept around the elements' bounding box

/// The mask as 0/255 bytes, cropped to `lo`..`hi` (inclusive).
vtkSmartPointer<vtkImageData> croppedMask(const LumenGrid& grid, const std::array<int, 3>& lo,
                                          const std::array<int, 3>& hi) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1);
    image->SetSpacing(grid.spacingMm[0], grid.spacingMm[1], grid.spacingMm[2]);
    image->SetOrigin(grid.originMm[0] + lo[0] * grid.spacingMm[0],
                     grid.originMm[1] + lo[1] * grid.spacingMm[1],
                     grid.originMm[2] + lo[2] * grid.spacingMm[2]);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    auto* out = static_cast<std::uint8_t*>(image->GetScalarPointer());
    for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j) {
            const std::uint8_t* in = grid.voxels + grid.linear(lo[0], j, k);
            for (int i = 0; i <= hi[0] - lo[0]; ++i)
                *out++ = in[i] ? 255 : 0;
        }
    return image;
}

} // namespace

WallMeshAreas WallMeshAreas::compute(const LumenGrid& grid, const std::array<int, 3>& lo,
                                     const std::array<int, 3>& hi, int elementCount,
                                     const std::function<int(const glm::dvec3&)>& nearest,
                                     const std::function<glm::vec3(int)>& inward) {
    WallMeshAreas out;
    out.areaMm2.assign(static_cast<std::size_t>(elementCount), 0.0f);
    out.normal.assign(static_cast<std::size_t>(elementCount), glm::vec3(0.0f));
    if (elementCount == 0)
        return out;
    std::array<int, 3> from{}, to{};
    for (int a = 0; a < 3; ++a) {
        from[a] = std::max(0, lo[a] - kMargin);
        to[a] = std::min(grid.dims[a] - 1, hi[a] + kMargin);
    }
    vtkNew<vtkImageGaussianSmooth> smooth;
    smooth->SetInputData(croppedMask(grid, from, to));
    smooth->SetDimensionality(3);
    smooth->SetStandardDeviations(kBlurVoxels, kBlurVoxels, kBlurVoxels);
    smooth->SetRadiusFactors(2.5, 2.5, 2.5);
    vtkNew<vtkFlyingEdges3D> contour;
    contour->SetInputConnection(smooth->GetOutputPort());
    contour->SetValue(0, 127.5);
    contour->ComputeNormalsOff();
    contour->ComputeGradientsOff();
    contour->ComputeScalarsOff();
    contour->Update();
    vtkPolyData* mesh = contour->GetOutput();
    vtkPoints* points = mesh->GetPoints();
    if (!points)
        return out;
    std::vector<glm::dvec3> sum(static_cast<std::size_t>(elementCount), glm::dvec3(0.0));
    std::vector<double> area(static_cast<std::size_t>(elementCount), 0.0);
    vtkCellArray* polys = mesh->GetPolys();
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);) {
        if (n != 3)
            continue;
        glm::dvec3 p[3];
        for (int c = 0; c < 3; ++c) {
            double q[3];
            points->GetPoint(ids[c], q);
            p[c] = {q[0], q[1], q[2]};
        }
        const glm::dvec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
        const double a = 0.5 * glm::length(cross);
        if (!(a > 0.0))
            continue;
        const int e = nearest((p[0] + p[1] + p[2]) / 3.0);
        if (e < 0)
            continue;
        const glm::dvec3 facing = glm::dot(cross, glm::dvec3(inward(e))) < 0.0 ? -cross : cross;
        sum[static_cast<std::size_t>(e)] += 0.5 * facing; // area-weighted: |cross| = 2 area
        area[static_cast<std::size_t>(e)] += a;
    }
    for (std::size_t e = 0; e < area.size(); ++e) {
        out.areaMm2[e] = static_cast<float>(area[e]);
        const double len = glm::length(sum[e]);
        if (len > 1e-12)
            out.normal[e] = glm::vec3(sum[e] / len);
    }
    return out;
}

} // namespace wvc
