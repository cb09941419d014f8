#pragma once
/// @file StudyRegions.h
/// @brief The regions and bridges preparation decided on, looked up and kept up to date.

#include "wvc/study/CenterlineExtractor.h"
#include "wvc/study/Study.h"

#include <array>
#include <vector>

namespace wvc {

/// @brief Lookups and bookkeeping on Study::regions and StudyInfo::regions / bridges.
class StudyRegions {
public:
    /// The region id at voxel (i, j, k) of the study grid; 0 outside any region or without a
    /// region volume.
    static int idAt(const Study& study, const std::array<int, 3>& ijk);
    /// The region id at a point (mm, grid world: origin + index * spacing), nearest voxel.
    static int idAtMm(const Study& study, const std::array<double, 3>& xyzMm);
    /// The region with this id, or null.
    static const StudyRegion* find(const StudyInfo& info, int id);
    /// Sets each region's `kept` from the lumen: kept when at least half of its voxels are.
    static void updateKept(Study& study);
    /// The bridges of a centerline's joins (mm ends), rectum first.
    static std::vector<StudyBridge> bridgesOf(const std::vector<CenterlineJoin>& joins,
                                              const StudyInfo& grid);
};

} // namespace wvc
