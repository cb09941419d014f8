#pragma once
/// @file SliceStackResampler.h
/// @brief Puts a slice stack with uneven spacing or gantry tilt onto a rectilinear grid.

#include "SeriesGeometry.h"

#include "wvc/core/Progress.h"

#include <array>

namespace wvc {

/// @brief Resamples sorted, parallel slices (uneven gaps along the normal and/or in-plane
/// shifts from gantry tilt) onto a grid with axes (row, column, normal): in-plane spacing
/// unchanged, uniform spacing along the normal (the series' median gap), in-plane extent
/// grown to cover every shifted slice. Bilinear within slices, linear between them; voxels
/// outside the scanned field are -1024 HU. The result is exact for parallel slice planes.
class SliceStackResampler {
public:
    SliceStackResampler(const SliceStack& stack, const SeriesGeometry& geometry);

    /// Dimensions of the output grid (check them before calling resample()).
    std::array<int, 3> outputDims() const { return dims_; }
    double sliceSpacing() const { return spacingK_; }
    /// A VTK_SHORT image whose origin is the LPS position of voxel 0 and whose spacing is
    /// (pixel spacing i, pixel spacing j, sliceSpacing()). Throws CancelledError.
    vtkSmartPointer<vtkImageData> resample(const Progress& progress) const;

private:
    struct SliceSample {
        int slice = 0;   ///< input slice
        int offsetI = 0; ///< input column = output column + offsetI (+ fracI)
        int offsetJ = 0; ///< input row = output row + offsetJ (+ fracJ)
        float fracI = 0.0f;
        float fracJ = 0.0f;
    };
    SliceSample sampleFor(int slice) const;
    void accumulateSlice(const SliceSample& s, float weight, float* plane) const;

    const SliceStack& stack_;
    const SeriesGeometry& geometry_;
    std::array<int, 3> dims_{};
    double spacingK_ = 1.0;
    double startI_ = 0.0; ///< mm along the row direction of output column 0, from pixel (0,0)
    double startJ_ = 0.0; ///< mm along the column direction of output row 0
};

} // namespace wvc
