/// @file RegionMap.cxx
/// @brief Region runs, their table and the painted id volume.

#include "RegionMap.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace wvc {

void RegionMap::add(const LumenComponents& comps, const std::vector<std::string>& kinds,
                    const std::vector<char>& kept) {
    const auto& cs = comps.components();
    std::vector<int> idOf(cs.size(), 0);
    std::vector<double> bestToCentre(cs.size(), std::numeric_limits<double>::max());
    const double voxelMl = spacing_[0] * spacing_[1] * spacing_[2] / 1000.0;
    for (std::size_t c = 0; c < cs.size(); ++c) {
        if (kinds[c].empty() || regions_.size() >= kMaxRegions)
            continue;
        StudyRegion region;
        region.id = int(regions_.size()) + 1;
        region.kind = kinds[c];
        region.kept = kept[c] != 0;
        region.volumeMl = double(cs[c].voxels) * voxelMl;
        regions_.push_back(region);
        idOf[c] = region.id;
    }
    for (std::size_t r = 0; r < comps.runs().size(); ++r) {
        const int c = comps.componentOfRun(r);
        if (!idOf[size_t(c)])
            continue;
        const LumenComponents::Run& run = comps.runs()[r];
        runs_.push_back({run, idOf[size_t(c)]});
        // The region's centre is the run middle nearest its bounding box's centre: a voxel
        // of the region, so going there lands inside it.
        const auto& comp = cs[size_t(c)];
        const double mid[3] = {0.5 * (run.i0 + run.i1 - 1), double(run.j), double(run.k)};
        double d = 0;
        for (int a = 0; a < 3; ++a) {
            const double e = (mid[a] - 0.5 * (comp.lo[a] + comp.hi[a])) * spacing_[a];
            d += e * e;
        }
        if (d < bestToCentre[size_t(c)]) {
            bestToCentre[size_t(c)] = d;
            StudyRegion& region = regions_[size_t(idOf[size_t(c)] - 1)];
            const int i = (run.i0 + run.i1 - 1) / 2;
            region.centreMm = {origin_[0] + i * spacing_[0], origin_[1] + run.j * spacing_[1],
                               origin_[2] + run.k * spacing_[2]};
        }
    }
}

vtkSmartPointer<vtkImageData> RegionMap::paint(vtkImageData* like) const {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetExtent(like->GetExtent());
    image->SetSpacing(like->GetSpacing());
    image->SetOrigin(like->GetOrigin());
    image->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
    image->GetPointData()->GetScalars()->SetName("region");
    auto* ids = static_cast<std::uint16_t*>(image->GetScalarPointer());
    std::fill(ids, ids + grid_.voxels(), std::uint16_t(0));
    for (const RegionRun& r : runs_) {
        std::uint16_t* row = ids + grid_.index(0, r.run.j, r.run.k);
        for (int i = r.run.i0; i < r.run.i1; ++i)
            row[i] = std::uint16_t(r.id);
    }
    return image;
}

} // namespace wvc
