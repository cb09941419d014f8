#pragma once
/// @file LumenSegmenter.h
/// @brief Colon lumen segmentation with electronic cleansing of tagged fluid.

#include "wvc/core/Progress.h"
#include "wvc/study/Study.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

namespace wvc {

/// @brief What the segmentation found, for the CLI, study.json notes and tests.
struct LumenStats {
    int gasComponents = 0;             ///< gas regions inside the body before selection
    int componentsKept = 0;            ///< gas regions kept as colon
    int lungComponents = 0;            ///< gas regions dropped as lung
    long long lumenVoxels = 0;         ///< voxels of the final mask
    long long gasVoxels = 0;           ///< kept gas voxels (after boundary growth)
    long long fluidVoxelsCleansed = 0; ///< tagged-fluid voxels joined to the lumen
    long long rimVoxels = 0;           ///< air-fluid partial-volume rim voxels joined
    long long holeVoxelsFilled = 0;    ///< small enclosed holes filled
    int fluidRegionsWithoutLevel = 0;  ///< tagged regions touching the gas, left out
    int stomachComponents = 0;         ///< gas regions dropped as the stomach
    int outsideObjects = 0;            ///< regions beside the body (table, ...) left out
    long long catheterVoxels = 0;      ///< a rectal catheter's air channel, taken out
    /// Grid position where the catheter's channel opens into the rectum; -1 when none.
    std::array<int, 3> catheterEnd{-1, -1, -1};
    /// Which voxel axis points down (0-2) and its sign, from the levels or the fallback.
    int downAxis = 1, downSign = 1;
    std::vector<std::string> notes; ///< one sentence per decision worth telling
};

/// @brief The lumen mask (VTK_UNSIGNED_CHAR, 1 = colon lumen, the CT's grid) and its stats,
/// with the regions decided on (kept or dropped) for the radiologist's corrections.
struct LumenSegmentation {
    vtkSmartPointer<vtkImageData> lumen;
    LumenStats stats;
    /// VTK_UNSIGNED_SHORT: the id of the region (`regions`) each voxel belongs to, 0 none.
    /// Gas regions (colon, lung, stomach, small gas regions) and the tagged pools that meet
    /// the lumen, kept or not.
    vtkSmartPointer<vtkImageData> regionIds;
    std::vector<StudyRegion> regions;
};

/// @brief Segments the colon lumen from a CT colonography scan (int16 HU).
///
/// Steps: light [1 2 1] smoothing; gas = smoothed HU below gasHu; the body is what is not
/// low-density air connected to the in-plane border of each axial slice (so air outside the
/// body drops out even where the colon reaches the first or last slice); gas regions inside the
/// body are labelled (6-connected); lung regions (a lung-like darkest quartile, brighter than
/// lungP25Hu, in a region of at least lungMinMl or one touching the superior end) are dropped; the
/// colon is the largest region plus every region of at least keepFraction of it, or of at least
/// elongatedFraction of it when it is tube-like (bounding-box diagonal >= minElongation
/// equivalent-sphere diameters); kept gas grows up to growVoxels into voxels below boundaryHu (the
/// partial-volume half of the wall edge). Electronic cleansing: which way is down comes from
/// the air-fluid levels (the axis direction along which most fluid has gas straight above,
/// else the patient lying supine); tagged-fluid regions (above fluidHu, >= minFluidMl) join
/// the lumen when they meet the kept gas at an air-fluid level (gas within levelReachVoxels
/// straight above, over a horizontal patch of at least minLevelAreaMm2 and minLevelWidthMm
/// both ways), however small that level is beside the pool (a segment filled with fluid
/// meets the gas only at its ends), and so does the partial-volume rim between gas and fluid
/// (voxels within rimVoxels of both). Contrast beyond the colon wall and a catheter's wall
/// have no such level. Small enclosed holes (up to maxHoleMl) are filled; no morphological
/// closing, so polyps keep their shape.
class LumenSegmenter {
public:
    /// @brief Thresholds and rules; the defaults suit CT colonography at 0.5-2 mm voxels.
    struct Options {
        double gasHu = -700.0;             ///< gas core threshold (smoothed HU)
        double boundaryHu = -450.0;        ///< lumen edge: half way from gas to soft tissue
        int growVoxels = 2;                ///< boundary growth depth from the gas core
        double outsideHu = -400.0;         ///< air outside the body
        double lungP25Hu = -955.0;         ///< regions whose darkest quartile is brighter: lung
        double lungMinMl = 20.0;           ///< lung test: regions this big, or at the superior end
        double minComponentMl = 0.5;       ///< smaller gas regions are never colon
        double keepFraction = 0.25;        ///< of the largest region: kept whatever its shape
        double elongatedFraction = 0.01;   ///< of the largest region: kept when tube-like
        double minElongation = 2.5;        ///< bounding-box diagonal / equivalent diameter
        double minColonMl = 10.0;          ///< largest kept region smaller: no colon
        double fluidHu = 200.0;            ///< tagged fluid threshold (smoothed HU)
        int levelReachVoxels = 2;          ///< gas this close straight above fluid: a level
        double minLevelAreaMm2 = 40.0;     ///< a pool joins with an air-fluid level this large
        double minLevelWidthMm = 10.0;     ///< ... and this wide both ways (not a catheter)
        double minFluidMl = 0.1;           ///< smaller bright specks (calcium, vessels) stay out
        int rimVoxels = 2;                 ///< air-fluid rim thickness (voxels)
        double maxHoleMl = 1.0;            ///< enclosed holes up to this volume are filled
        double catheterMm = 8.0;           ///< gas channels this narrow leaving the body: catheter
        double stomachMinMl = 20.0;        ///< round gas this large under the left diaphragm...
        double stomachBelowLungMm = 40;    ///< ... its top this close under the lung base
        double stomachMaxElongation = 2.2; ///< ... and this round: the stomach
        int threads = 0;                   ///< 0 = all cores
    };

    /// Segments `ct` (VTK_SHORT HU; other scalar types are converted). axesLps: unit vectors
    /// of the i, j, k axes in LPS (StudyInfo::axesLps). Reports stage "segment" fractions.
    /// Throws NoColonError when the largest colon-like gas region is under minColonMl (an
    /// insufflated colon holds litres of gas; a head CT's sinuses a few mL), InputError on an
    /// unusable volume, CancelledError when cancelled.
    static LumenSegmentation segment(vtkImageData* ct, const std::array<double, 9>& axesLps,
                                     const Options& options, const Progress& progress = {});
    static LumenSegmentation segment(vtkImageData* ct, const std::array<double, 9>& axesLps,
                                     const Progress& progress = {}) {
        return segment(ct, axesLps, Options{}, progress);
    }
};

} // namespace wvc
