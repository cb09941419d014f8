#pragma once
/// @file RenderCleansing.h
/// @brief Electronic cleansing for display (private to wvc_rendering).

#include "wvc/study/Study.h"

namespace wvc {

/// @brief Makes the CT that the endoscopic view renders: tagged fluid, which the lumen mask
/// includes after cleansing, is turned into air so that the view shows the wall beneath it.
///
/// Lumen voxels brighter than the lumen edge (kLumenEdgeHu, the segmentation's partial-volume
/// boundary) can only be tagged fluid or the gas-fluid rim; they become -1000 HU. Everything
/// else keeps its value, so the partial-volume edge between gas and wall is untouched. The
/// distance field then describes exactly what is rendered, which keeps skipping exact.
class RenderCleansing {
public:
    static constexpr short kLumenEdgeHu = -450;
    static constexpr short kAirHu = -1000;

    /// The study's CT itself when there is nothing to cleanse (no lumen mask, another grid,
    /// not VTK_SHORT, or no fluid); otherwise a cleansed copy.
    static vtkSmartPointer<vtkImageData> displayCt(const Study& study);
};

} // namespace wvc
