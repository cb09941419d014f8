#include "wvc/phantom/Phantom.h"

#include "BodyModel.h"
#include "VolumeFilters.h"

#include "wvc/core/Error.h"

#include <vtkCleanPolyData.h>
#include <vtkFeatureEdges.h>
#include <vtkFillHolesFilter.h>
#include <vtkImageStencilToImage.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataToImageStencil.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace wvc {

namespace {

constexpr double kBodyMarginMm = 20.0; ///< soft tissue around the colon's bounding box
constexpr double kAirMarginMm = 10.0;  ///< air between the body box and the grid edge
constexpr double kVoxelizerNoiseSigmaHu = 10.0;
constexpr std::uint32_t kNoiseSeed = 20240607u;

vtkIdType openEdgeCount(vtkPolyData* mesh) {
    vtkNew<vtkFeatureEdges> edges;
    edges->SetInputData(mesh);
    edges->BoundaryEdgesOn();
    edges->NonManifoldEdgesOn();
    edges->FeatureEdgesOff();
    edges->ManifoldEdgesOff();
    edges->Update();
    return edges->GetOutput()->GetNumberOfCells();
}

/// Cleaned triangles of the surface, holes filled when it is not closed.
vtkSmartPointer<vtkPolyData> closedSurface(vtkPolyData* surface) {
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(surface);
    vtkNew<vtkCleanPolyData> clean;
    clean->SetInputConnection(triangles->GetOutputPort());
    clean->Update();
    vtkSmartPointer<vtkPolyData> mesh = clean->GetOutput();
    if (openEdgeCount(mesh) == 0)
        return mesh;
    vtkNew<vtkFillHolesFilter> fill;
    fill->SetInputData(mesh);
    fill->SetHoleSize(1e6);
    fill->Update();
    return fill->GetOutput();
}

VolumeGrid gridAround(const double bounds[6], double spacingMm, int kMaxDim) {
    double extent = 0;
    for (int a = 0; a < 3; ++a)
        extent = std::max(extent, bounds[2 * a + 1] - bounds[2 * a]);
    const double pad = kBodyMarginMm + kAirMarginMm;
    const double spacing = std::max(spacingMm, (extent + 2 * pad) / (kMaxDim - 1));
    VolumeGrid g;
    int* dims[3] = {&g.nx, &g.ny, &g.nz};
    double* origin[3] = {&g.origin.x, &g.origin.y, &g.origin.z};
    for (int a = 0; a < 3; ++a) {
        const double lo = bounds[2 * a] - pad, hi = bounds[2 * a + 1] + pad;
        *dims[a] = std::min(kMaxDim, static_cast<int>(std::ceil((hi - lo) / spacing)) + 1);
        *origin[a] = lo;
    }
    g.spacing = Vec3(spacing, spacing, spacing);
    return g;
}

vtkSmartPointer<vtkImageData> insideMask(vtkPolyData* mesh, const VolumeGrid& g) {
    vtkNew<vtkPolyDataToImageStencil> stencil;
    stencil->SetInputData(mesh);
    stencil->SetOutputOrigin(g.origin.x, g.origin.y, g.origin.z);
    stencil->SetOutputSpacing(g.spacing.x, g.spacing.y, g.spacing.z);
    stencil->SetOutputWholeExtent(0, g.nx - 1, 0, g.ny - 1, 0, g.nz - 1);
    vtkNew<vtkImageStencilToImage> toImage;
    toImage->SetInputConnection(stencil->GetOutputPort());
    toImage->SetInsideValue(1);
    toImage->SetOutsideValue(0);
    toImage->SetOutputScalarTypeToUnsignedChar();
    toImage->Update();
    auto mask = vtkSmartPointer<vtkImageData>::New();
    mask->DeepCopy(toImage->GetOutput());
    mask->SetOrigin(g.origin.x, g.origin.y, g.origin.z);
    return mask;
}

bool insideBodyBox(const VolumeGrid& g, int i, int j, int k) {
    const double airVoxels[3] = {kAirMarginMm / g.spacing.x, kAirMarginMm / g.spacing.y,
                                 kAirMarginMm / g.spacing.z};
    return i >= airVoxels[0] && i <= g.nx - 1 - airVoxels[0] && j >= airVoxels[1] &&
           j <= g.ny - 1 - airVoxels[1] && k >= airVoxels[2] && k <= g.nz - 1 - airVoxels[2];
}

vtkSmartPointer<vtkImageData> ctFromMask(vtkImageData* mask, const VolumeGrid& g) {
    auto ct = vtkSmartPointer<vtkImageData>::New();
    ct->SetDimensions(g.nx, g.ny, g.nz);
    ct->SetSpacing(g.spacing.x, g.spacing.y, g.spacing.z);
    ct->SetOrigin(g.origin.x, g.origin.y, g.origin.z);
    ct->AllocateScalars(VTK_SHORT, 1);
    auto* out = static_cast<std::int16_t*>(ct->GetScalarPointer());
    const auto* in = static_cast<const std::uint8_t*>(mask->GetScalarPointer());
    std::size_t v = 0;
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i, ++v) {
                const bool body = insideBodyBox(g, i, j, k);
                out[v] = in[v] || !body ? BodyModel::kAir : BodyModel::kSoftTissue;
            }
    return ct;
}

} // namespace

Phantom voxelizeColonSurface(vtkPolyData* colonSurfaceMm, double spacingMm,
                             const Progress& progress) {
    return voxelizeColonSurface(colonSurfaceMm, spacingMm, 256, progress);
}

vtkSmartPointer<vtkPolyData> readColonSurface(const std::string& path) {
    vtkSmartPointer<vtkPolyData> surface;
    const bool xml = path.size() > 4 && path.compare(path.size() - 4, 4, ".vtp") == 0;
    if (xml) {
        vtkNew<vtkXMLPolyDataReader> reader;
        if (!reader->CanReadFile(path.c_str()))
            throw InputError("cannot read the colon surface " + path +
                             " (not a VTK XML polydata file)");
        reader->SetFileName(path.c_str());
        reader->Update();
        surface = reader->GetOutput();
    } else {
        vtkNew<vtkPolyDataReader> reader;
        reader->SetFileName(path.c_str());
        if (!reader->OpenVTKFile() || !reader->ReadHeader())
            throw InputError("cannot read the colon surface " + path +
                             " (not a VTK legacy polydata file)");
        reader->CloseVTKFile();
        reader->Update();
        surface = reader->GetOutput();
    }
    if (!surface || surface->GetNumberOfPolys() == 0)
        throw InputError("the colon surface " + path + " holds no polygons");
    return surface;
}

Phantom voxelizeColonSurface(vtkPolyData* colonSurfaceMm, double spacingMm, int maxDim,
                             const Progress& progress) {
    if (maxDim < 16 || maxDim > 2048)
        throw InputError("voxelization: the grid limit must be 16 to 2048 voxels per axis");
    if (!colonSurfaceMm || colonSurfaceMm->GetNumberOfPolys() == 0)
        throw InputError("colon surface has no polygons");
    if (!(spacingMm > 0.1 && spacingMm < 50))
        throw InputError("voxelization spacing must be between 0.1 and 50 mm");
    progress("voxelize: surface", 0.0);
    vtkSmartPointer<vtkPolyData> mesh = closedSurface(colonSurfaceMm);
    double bounds[6];
    mesh->GetBounds(bounds);
    for (double b : bounds)
        if (!std::isfinite(b))
            throw InputError("colon surface has non-finite coordinates");
    const VolumeGrid g = gridAround(bounds, spacingMm, maxDim);
    progress.check();
    progress("voxelize: stencil", 0.3);
    Phantom phantom;
    phantom.truth.trueLumen = insideMask(mesh, g);
    progress.check();
    progress("voxelize: ct", 0.7);
    phantom.ct = ctFromMask(phantom.truth.trueLumen, g);
    auto* ct = static_cast<std::int16_t*>(phantom.ct->GetScalarPointer());
    VolumeFilters::gaussianBlur(ct, g, Vec3(0.5, 0.5, 0.5));
    VolumeFilters::addNoise(ct, g.voxelCount(), kVoxelizerNoiseSigmaHu, kNoiseSeed);
    PhantomTruth& t = phantom.truth;
    t.dims = {g.nx, g.ny, g.nz};
    t.spacingMm = {g.spacing.x, g.spacing.y, g.spacing.z};
    t.originMm = {g.origin.x, g.origin.y, g.origin.z};
    const auto* lumen = static_cast<const std::uint8_t*>(t.trueLumen->GetScalarPointer());
    t.lumenVoxels = std::count(lumen, lumen + g.voxelCount(), std::uint8_t(1));
    t.size = "voxelized";
    progress("voxelize: done", 1.0);
    return phantom;
}

std::vector<std::array<double, 3>> readColonPath(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw IoError("cannot read " + path);
    const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
    if (json.is_discarded() || !json.is_object() || !json.contains("points") ||
        !json.at("points").is_array())
        throw InputError(path + " is not a path file ({\"points\": [[x, y, z], ...]})");
    std::vector<std::array<double, 3>> points;
    for (const auto& p : json.at("points")) {
        if (!p.is_array() || p.size() != 3 || !p.at(0).is_number() || !p.at(1).is_number() ||
            !p.at(2).is_number())
            throw InputError(path + ": a path point is not [x, y, z]");
        points.push_back({p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()});
    }
    if (points.size() < 2)
        throw InputError(path + " holds fewer than two path points");
    return points;
}

} // namespace wvc
