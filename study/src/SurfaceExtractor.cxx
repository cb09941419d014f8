/// @file SurfaceExtractor.cxx
/// @brief Lumen mask -> smoothed, decimated boundary mesh.

#include "wvc/study/SurfaceExtractor.h"

#include "LumenVolumeOps.h"

#include "wvc/core/Error.h"

#include <vtkFlyingEdges3D.h>
#include <vtkPointData.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>
#include <vtkTriangleFilter.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <thread>

namespace wvc {

namespace {

/// Lumen bounding box and number of boundary voxels (lumen voxels with a non-lumen face
/// neighbour, the grid edge counting as non-lumen).
struct MaskExtent {
    std::array<int, 3> lo{}, hi{};
    long long boundary = 0;
    bool empty = true;
};

MaskExtent measureMask(const std::uint8_t* m, const LumenGrid& g) {
    MaskExtent e;
    e.lo = {g.nx, g.ny, g.nz};
    e.hi = {-1, -1, -1};
    const std::size_t sy = std::size_t(g.nx), sz = sy * g.ny;
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                const std::size_t v = g.index(i, j, k);
                if (!m[v])
                    continue;
                e.lo = {std::min(e.lo[0], i), std::min(e.lo[1], j), std::min(e.lo[2], k)};
                e.hi = {std::max(e.hi[0], i), std::max(e.hi[1], j), std::max(e.hi[2], k)};
                const bool inner = i > 0 && i + 1 < g.nx && j > 0 && j + 1 < g.ny && k > 0 &&
                                   k + 1 < g.nz && m[v - 1] && m[v + 1] && m[v - sy] && m[v + sy] &&
                                   m[v - sz] && m[v + sz];
                e.boundary += !inner;
            }
    e.empty = e.hi[0] < 0;
    return e;
}

/// Block-averaged, [1 2 1]-smoothed float copy of the mask around its bounding box (with a
/// margin so the surface closes), on a grid f times coarser, placed in world coordinates.
vtkSmartPointer<vtkImageData> smoothedCrop(vtkImageData* mask, const MaskExtent& e, int f,
                                           int threads) {
    int dims[3];
    mask->GetDimensions(dims);
    const LumenGrid g{dims[0], dims[1], dims[2]};
    const auto* m = static_cast<const std::uint8_t*>(mask->GetScalarPointer());
    std::array<int, 3> n{}, start{};
    for (int a = 0; a < 3; ++a) {
        start[a] = e.lo[a] - 2 * f;
        n[a] = (e.hi[a] - e.lo[a] + 1 + 4 * f + f - 1) / f;
    }
    double origin[3], spacing[3];
    mask->GetOrigin(origin);
    mask->GetSpacing(spacing);
    auto out = vtkSmartPointer<vtkImageData>::New();
    out->SetDimensions(n[0], n[1], n[2]);
    double outSpacing[3], outOrigin[3];
    for (int a = 0; a < 3; ++a) {
        outSpacing[a] = spacing[a] * f;
        // A block's average sits at the centre of its f voxels.
        outOrigin[a] = origin[a] + (start[a] + 0.5 * (f - 1)) * spacing[a];
    }
    out->SetSpacing(outSpacing);
    out->SetOrigin(outOrigin);
    out->AllocateScalars(VTK_FLOAT, 1);
    auto* o = static_cast<float*>(out->GetScalarPointer());
    const float norm = 1.0f / float(f * f * f);
    LumenVolumeOps::parallelFor(n[2], threads, [&](int k0, int k1) {
        for (int k = k0; k < k1; ++k)
            for (int j = 0; j < n[1]; ++j)
                for (int i = 0; i < n[0]; ++i) {
                    int sum = 0;
                    for (int c = 0; c < f; ++c)
                        for (int b = 0; b < f; ++b)
                            for (int a = 0; a < f; ++a) {
                                const int x = start[0] + i * f + a, y = start[1] + j * f + b,
                                          z = start[2] + k * f + c;
                                if (x >= 0 && y >= 0 && z >= 0 && x < g.nx && y < g.ny && z < g.nz)
                                    sum += m[g.index(x, y, z)] != 0;
                            }
                    o[(std::size_t(k) * n[1] + j) * n[0] + i] = float(sum) * norm;
                }
    });
    return out;
}

/// [1 2 1] smoothing of a float volume along each axis, in place.
void smoothFloat(vtkImageData* img) {
    int n[3];
    img->GetDimensions(n);
    auto* p = static_cast<float*>(img->GetScalarPointer());
    const std::size_t stride[3] = {1, std::size_t(n[0]), std::size_t(n[0]) * n[1]};
    std::vector<float> line(std::max({n[0], n[1], n[2]}));
    for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        for (int b = 0; b < n[w]; ++b)
            for (int a = 0; a < n[u]; ++a) {
                float* base = p + a * stride[u] + b * stride[w];
                for (int x = 0; x < n[axis]; ++x)
                    line[x] = base[x * stride[axis]];
                for (int x = 0; x < n[axis]; ++x) {
                    const float l = line[std::max(0, x - 1)],
                                r = line[std::min(n[axis] - 1, x + 1)];
                    base[x * stride[axis]] = 0.25f * (l + 2.0f * line[x] + r);
                }
            }
    }
}

vtkSmartPointer<vtkPolyData> meshFromField(vtkImageData* field, const SurfaceExtractor::Options& o,
                                           const Progress& progress) {
    auto contour = vtkSmartPointer<vtkFlyingEdges3D>::New();
    contour->SetInputData(field);
    contour->SetValue(0, 0.5);
    contour->ComputeNormalsOff();
    contour->ComputeGradientsOff();
    contour->ComputeScalarsOff();
    contour->Update();
    progress.check();
    progress("surface", 0.5);
    vtkSmartPointer<vtkPolyData> mesh = contour->GetOutput();
    if (o.smoothingIterations > 0 && mesh->GetNumberOfPolys() > 0) {
        auto sinc = vtkSmartPointer<vtkWindowedSincPolyDataFilter>::New();
        sinc->SetInputData(mesh);
        sinc->SetNumberOfIterations(o.smoothingIterations);
        sinc->SetPassBand(o.passBand);
        sinc->NormalizeCoordinatesOn();
        sinc->BoundarySmoothingOff();
        sinc->FeatureEdgeSmoothingOff();
        sinc->NonManifoldSmoothingOn();
        sinc->Update();
        mesh = sinc->GetOutput();
    }
    progress.check();
    progress("surface", 0.7);
    const vtkIdType polys = mesh->GetNumberOfPolys();
    if (polys > o.maxTriangles) {
        auto decimate = vtkSmartPointer<vtkQuadricDecimation>::New();
        decimate->SetInputData(mesh);
        // Aim a little under the bound: the reduction is approximate.
        decimate->SetTargetReduction(1.0 - 0.97 * double(o.maxTriangles) / double(polys));
        decimate->VolumePreservationOn();
        decimate->Update();
        mesh = decimate->GetOutput();
    }
    return mesh;
}

} // namespace

vtkSmartPointer<vtkPolyData> SurfaceExtractor::extract(vtkImageData* lumen, const Options& o,
                                                       const Progress& progress) {
    if (!lumen || lumen->GetScalarType() != VTK_UNSIGNED_CHAR ||
        lumen->GetNumberOfScalarComponents() != 1)
        throw InputError("the surface needs a one-component unsigned char lumen mask");
    progress.check();
    progress("surface", 0.0);
    int dims[3];
    lumen->GetDimensions(dims);
    const LumenGrid g{dims[0], dims[1], dims[2]};
    const MaskExtent e =
        measureMask(static_cast<const std::uint8_t*>(lumen->GetScalarPointer()), g);
    if (e.empty)
        return vtkSmartPointer<vtkPolyData>::New();
    // Flying edges gives about two triangles per boundary voxel at full resolution.
    int f = 1;
    while (f < 4 && 2.0 * double(e.boundary) / double(f * f) > 1.5 * o.maxTriangles)
        ++f;
    const int threads =
        o.threads > 0 ? o.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    vtkSmartPointer<vtkImageData> field = smoothedCrop(lumen, e, f, threads);
    smoothFloat(field);
    progress.check();
    progress("surface", 0.2);
    vtkSmartPointer<vtkPolyData> mesh = meshFromField(field, o, progress);
    auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
    normals->SetInputData(mesh);
    normals->SplittingOff();
    normals->ConsistencyOff();
    normals->ComputePointNormalsOn();
    normals->Update();
    vtkSmartPointer<vtkPolyData> out = normals->GetOutput();
    progress("surface", 1.0);
    return out;
}

} // namespace wvc
