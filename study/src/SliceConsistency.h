#pragma once
/// @file SliceConsistency.h
/// @brief Private to the DICOM reader: slices that do not look like their neighbours.

#include <vtkImageData.h>

#include <vector>

namespace wvc {

/// @brief Finds slices whose pixels do not correlate with either neighbour while the
/// neighbours correlate with each other: what a corrupt compressed slice decodes to (noise,
/// stripes, a blank) when the decoder says nothing. Anatomy changes smoothly from slice to
/// slice at any CT slice thickness, so neighbours of a sound slice correlate strongly.
class SliceConsistency {
public:
    /// @brief A slice that stands out, with its correlations.
    struct Outlier {
        int slice = 0;             ///< k index
        double withNeighbours = 0; ///< the better of its correlations with k-1 and k+1
        double acrossIt = 0;       ///< correlation of the neighbours around it
    };
    /// Slices along k of `image` (one component, any scalar type) that stand out.
    static std::vector<Outlier> outliers(vtkImageData* image);
    static constexpr double kLowCorrelation = 0.5;  ///< a slice this unlike both neighbours...
    static constexpr double kHighCorrelation = 0.8; ///< ... whose neighbours are this alike
};

} // namespace wvc
