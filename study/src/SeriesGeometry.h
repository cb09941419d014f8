#pragma once
/// @file SeriesGeometry.h
/// @brief Where the slices of a DICOM series lie: spacing along the slice normal (even,
/// uneven, gaps) and in-plane shifts between slices (gantry tilt).

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

namespace wvc {

using Vec3 = std::array<double, 3>;

/// @brief The slices of one series, sorted, with the patient-space position of each.
struct SliceStack {
    vtkSmartPointer<vtkImageData> hu; ///< VTK_SHORT, slice k = positions[k]
    Vec3 rowDirection{1, 0, 0};       ///< LPS unit vector along a row (i grows)
    Vec3 columnDirection{0, 1, 0};    ///< LPS unit vector down a column (j grows)
    double pixelSpacingI = 1.0;       ///< mm between columns
    double pixelSpacingJ = 1.0;       ///< mm between rows
    std::vector<Vec3> positions;      ///< LPS position of pixel (0,0) of each slice
};

/// @brief Analyses the slice positions of a SliceStack whose slices are sorted ascending
/// along the normal (row x column). The constructor throws InputError for duplicate slices,
/// missing slices (a gap far wider than the series' spacing) and non-orthogonal orientation.
class SeriesGeometry {
public:
    explicit SeriesGeometry(const SliceStack& stack);

    Vec3 normal() const { return normal_; }
    /// Offset of each slice along the normal, relative to slice 0 (ascending, first 0).
    const std::vector<double>& offsets() const { return offsets_; }
    /// In-plane shift of each slice relative to slice 0, mm along (row, column) direction.
    const std::vector<std::array<double, 2>>& shifts() const { return shifts_; }
    double medianSpacing() const { return medianSpacing_; }
    double minSpacing() const { return minSpacing_; }
    double maxSpacing() const { return maxSpacing_; }
    /// True when all gaps match the median within 2 %.
    bool evenlySpaced() const { return evenlySpaced_; }
    /// True when slices are shifted in-plane against each other (gantry tilt).
    bool tilted() const { return tilted_; }
    /// Angle between the slice normal and the direction the slices are stacked in.
    double tiltDegrees() const { return tiltDegrees_; }

private:
    void computeOffsets(const SliceStack& stack);
    void computeSpacing(const SliceStack& stack);
    void refuseGaps(const SliceStack& stack) const;
    void computeTilt(const SliceStack& stack);

    Vec3 normal_{0, 0, 1};
    std::vector<double> offsets_;
    std::vector<std::array<double, 2>> shifts_;
    double medianSpacing_ = 1.0;
    double minSpacing_ = 1.0;
    double maxSpacing_ = 1.0;
    bool evenlySpaced_ = true;
    bool tilted_ = false;
    double tiltDegrees_ = 0.0;
};

} // namespace wvc
