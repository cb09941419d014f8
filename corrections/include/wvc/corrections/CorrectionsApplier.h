#pragma once
/// @file CorrectionsApplier.h
/// @brief Applies the radiologist's corrections to a prepared study: the lumen from the
/// prepared one and the regions, then the distance field, centerline and surface again.

#include "wvc/core/Progress.h"
#include "wvc/corrections/Corrections.h"
#include "wvc/study/Study.h"

#include <map>
#include <string>
#include <vector>

namespace wvc {

/// @brief What applying corrections did.
struct CorrectionOutcome {
    long long voxelsAdded = 0;              ///< lumen voxels the included regions added
    long long voxelsRemoved = 0;            ///< lumen voxels the excluded regions took away
    std::map<std::string, double> timingsS; ///< lumen, distance, centerline, surface
    std::vector<std::string> notes;         ///< one per correction, as in study.json
};

/// @brief Recomputes a study from its prepared lumen and a set of corrections.
///
/// The lumen is the prepared lumen (Study::preparedLumen, or Study::lumen before any
/// correction) with each included region's voxels added (grown by growVoxels into the
/// wall's partial-volume half, below boundaryHu, as preparation grows the kept gas) and each
/// excluded region's voxels taken out (with the grown shell around them that no other region
/// holds). No re-segmentation: the distance field, the centerline (through the waypoints,
/// the rectum end kept where it was) and the surface are computed again. The corrections'
/// notes replace those of earlier corrections and of the earlier centerline in
/// StudyInfo::notes. Empty corrections give back the prepared study.
class CorrectionsApplier {
public:
    /// @brief Settings (the preparation's defaults).
    struct Options {
        double stepMm = 1.0;        ///< centerline step
        double boundaryHu = -450.0; ///< growth of included gas into the wall's edge
        double gasHu = -700.0;      ///< darker voxels are gas, never a grown shell
        int growVoxels = 2;
        int threads = 0; ///< 0: all cores
    };

    /// Throws InputError for a region id the study does not have (or a study without
    /// regions, given include/exclude ids), NoColonError when nothing is left for a
    /// centerline, CancelledError when cancelled.
    static CorrectionOutcome apply(Study& study, const Corrections& corrections,
                                   const Options& options, const Progress& progress = {});
    static CorrectionOutcome apply(Study& study, const Corrections& corrections) {
        return apply(study, corrections, Options{});
    }
    /// Whether a study.json note comes from the centerline or from corrections (replaced
    /// when corrections are applied again).
    static bool isRouteNote(const std::string& note);
};

} // namespace wvc
