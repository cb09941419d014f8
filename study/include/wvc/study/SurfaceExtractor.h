#pragma once
/// @file SurfaceExtractor.h
/// @brief The colon surface for the overview: the lumen boundary as a triangle mesh.

#include "wvc/core/Progress.h"

#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace wvc {

/// @brief Extracts the lumen boundary as a smoothed, decimated triangle mesh in mm.
///
/// The mask is cropped to the lumen's bounding box, averaged over f x f x f blocks when the
/// full-resolution mesh would be far larger than the target (f chosen from the number of
/// boundary voxels), smoothed with a [1 2 1] kernel, contoured at 0.5 with vtkFlyingEdges3D,
/// smoothed with vtkWindowedSincPolyDataFilter, decimated with vtkQuadricDecimation to at most
/// maxTriangles and given point normals. Coordinates are world mm (origin + index * spacing).
class SurfaceExtractor {
public:
    /// @brief Mesh size and smoothing.
    struct Options {
        int maxTriangles = 200000;    ///< decimation target (upper bound)
        int smoothingIterations = 15; ///< windowed sinc iterations (0 = none)
        double passBand = 0.1;        ///< windowed sinc pass band
        int threads = 0;              ///< 0 = all cores
    };

    /// Mesh of the boundary of `lumen` (VTK_UNSIGNED_CHAR, nonzero = lumen). An empty mask
    /// gives an empty mesh. Reports stage "surface"; throws InputError on a bad mask,
    /// CancelledError when cancelled.
    static vtkSmartPointer<vtkPolyData> extract(vtkImageData* lumen, const Options& options,
                                                const Progress& progress = {});
    static vtkSmartPointer<vtkPolyData> extract(vtkImageData* lumen,
                                                const Progress& progress = {}) {
        return extract(lumen, Options{}, progress);
    }
};

} // namespace wvc
