#pragma once
/// @file CorrectionsApplier.h
/// @brief Applies the radiologist's corrections to a prepared study: the lumen from the
/// prepared one and the regions, then the distance field, centerline and surface again.

#include "wvc/core/Progress.h"
#include "wvc/corrections/Corrections.h"
#include "wvc/corrections/CorrectionsCache.h"
#include "wvc/study/Study.h"

#include <map>
#include <string>
#include <vector>

namespace wvc {

/// @brief What applying corrections did.
struct CorrectionOutcome {
    long long voxelsAdded = 0;   ///< lumen voxels the included regions added
    long long voxelsRemoved = 0; ///< lumen voxels the excluded regions took away
    /// lumen, distance, centerline, surface (the surface is made on a thread of its own
    /// while the centerline is routed; 0 when the lumen did not change)
    std::map<std::string, double> timingsS;
    bool lumenChanged = false;      ///< the lumen differs from the one the run before ended with
    double distanceShare = 0.0;     ///< share of the volume whose distances were transformed again
    int piecesReused = 0;           ///< lumen pieces whose route was kept from the run before
    int piecesRouted = 0;           ///< lumen pieces routed again
    std::vector<std::string> notes; ///< one per correction, as in study.json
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
///
/// With a CorrectionsCache, a re-run starts from what the run before (or warm()) left: only
/// the distances around the voxels that changed are transformed again (exactly; the result
/// is the same as a whole transform), the surface is made again only when the lumen
/// changed, and only the lumen pieces that changed are routed again.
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
                                   const Options& options, const Progress& progress = {},
                                   CorrectionsCache* cache = nullptr);
    /// Fills `cache` for the study as it stands, `applied` being the corrections it was made
    /// with: its lumen's exact distances and its pieces' routes. A workstation does this in the
    /// background when the reader first picks a correction tool, so that the first correction is as
    /// quick as the rest.
    static void warm(const Study& study, const Corrections& applied, CorrectionsCache& cache,
                     const Options& options, const Progress& progress = {});
    static CorrectionOutcome apply(Study& study, const Corrections& corrections) {
        return apply(study, corrections, Options{});
    }
    /// Whether a study.json note comes from the centerline or from corrections (replaced
    /// when corrections are applied again).
    static bool isRouteNote(const std::string& note);
};

} // namespace wvc
