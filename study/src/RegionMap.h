#pragma once
/// @file RegionMap.h
/// @brief Private to LumenSegmenter: the regions preparation decided on, as runs of voxels
/// with an id, painted into the region volume (regions.vti) at the end.

#include "LumenComponents.h"

#include "wvc/study/Study.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace wvc {

/// @brief Collects components of the segmentation's labellings (gas regions, fluid pools)
/// under one numbering, with their kind and whether they were kept, for the radiologist's
/// corrections. Stores runs, not voxels, so it costs little until painted.
class RegionMap {
public:
    /// Grid geometry of the CT (origin and spacing of index 0).
    RegionMap(const LumenGrid& grid, const std::array<double, 3>& originMm,
              const std::array<double, 3>& spacingMm)
        : grid_(grid), origin_(originMm), spacing_(spacingMm) {}

    /// Adds each component c of `comps` whose kinds[c] is not empty, with kept[c].
    void add(const LumenComponents& comps, const std::vector<std::string>& kinds,
             const std::vector<char>& kept);
    /// The regions in id order (ids from 1).
    const std::vector<StudyRegion>& regions() const { return regions_; }
    /// VTK_UNSIGNED_SHORT ids on `like`'s grid (later regions over earlier ones).
    vtkSmartPointer<vtkImageData> paint(vtkImageData* like) const;

    /// Largest number of regions the volume can hold.
    static constexpr std::size_t kMaxRegions = 65535;

private:
    /// @brief A run of one region.
    struct RegionRun {
        LumenComponents::Run run;
        int id;
    };
    LumenGrid grid_;
    std::array<double, 3> origin_, spacing_;
    std::vector<RegionRun> runs_;
    std::vector<StudyRegion> regions_;
};

} // namespace wvc
