#pragma once
/// @file FluidOnRoute.h
/// @brief Private to the preparation: tagged fluid that lies on the colon's route between two
/// kept segments belongs to the lumen, whether or not it touches the gas.

#include "wvc/study/CenterlineExtractor.h"

#include <vtkImageData.h>

#include <string>
#include <vector>

namespace wvc {

/// @brief Takes the tagged fluid that a join runs through into the lumen.
///
/// A join between two pieces of lumen that runs at least kMinFluidMm through tagged fluid
/// has found a segment filled with fluid (with no air-fluid level of its own, it was left
/// out). Each connected tagged region (above fluidHu) the join runs through joins the
/// lumen, with the voxels between it and the lumen, when the join runs along it (at least
/// half its extent: a segment filled with fluid lies along the colon's route, a small-bowel
/// loop beside it is crossed) and it is not larger than maxMl (bone).
class FluidOnRoute {
public:
    static constexpr double kMinFluidMm = 15.0;

    /// Adds the fluid to `lumen` (uint8, the CT's grid). Returns the voxels added; appends a
    /// note per region taken. With `regions` (uint16 ids, the CT's grid) and `table`, each
    /// region taken gets the next id there, kept.
    static long long include(vtkImageData* ct, vtkImageData* lumen,
                             const std::vector<CenterlineJoin>& joins, double fluidHu, double maxMl,
                             std::vector<std::string>& notes, vtkImageData* regions = nullptr,
                             std::vector<StudyRegion>* table = nullptr);
};

} // namespace wvc
