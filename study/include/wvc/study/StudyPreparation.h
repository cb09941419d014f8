#pragma once
/// @file StudyPreparation.h
/// @brief The preparation pipeline: scan -> lumen -> distance field -> centerline -> surface.

#include "wvc/core/Progress.h"
#include "wvc/study/LumenSegmenter.h"
#include "wvc/study/Study.h"
#include "wvc/study/SurfaceExtractor.h"
#include "wvc/study/VolumeReader.h"

#include <functional>
#include <string>

namespace wvc {

/// @brief One finished stage, for the CLI's progress lines.
struct PreparationStageReport {
    int index = 0;       ///< 1..5
    int count = 5;       ///< number of stages
    std::string stage;   ///< "load", "segment", "distance", "centerline", "surface"
    double seconds = 0;  ///< wall time of the stage
    std::string summary; ///< e.g. "812345 lumen voxels, 1 segment"
};

/// @brief Settings of the preparation.
struct PreparationOptions {
    double stepMm = 1.0;     ///< centerline step (camera spacing)
    int threads = 0;         ///< 0 = all cores
    std::string dicomSeries; ///< VolumeReadOptions::dicomSeries (empty: most slices)
    LumenSegmenter::Options segmentation;
    SurfaceExtractor::Options surface;
    /// Called after each stage (optional).
    std::function<void(const PreparationStageReport&)> onStageDone;
};

/// Prepares the scan at `input` (any format readCtVolume takes): stages "load", "segment",
/// "distance", "centerline", "surface", each timed into StudyInfo::timingsS and reported
/// through `progress` (stage name, fraction), cancellable between and inside stages
/// (CancelledError). Throws InputError (bad scan), NoColonError (no colon in it).
Study prepareStudy(const std::string& input, const PreparationOptions& options,
                   const Progress& progress = {});

/// The same from a volume already in memory (the "load" stage then costs `loadSeconds`).
Study prepareLoadedStudy(const LoadedVolume& volume, const PreparationOptions& options,
                         const Progress& progress = {}, double loadSeconds = 0.0);

/// The centerline polydata of a path: one polyline through xyzMm, point data "radius_mm".
vtkSmartPointer<vtkPolyData> makeCenterlinePolyData(const std::vector<CenterlinePoint>& path);

} // namespace wvc
