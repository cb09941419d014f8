#pragma once
/// @file CenterlineGeometry.h
/// @brief Private to CenterlineExtractor: polyline operations on the lumen's distance field.

#include <array>
#include <cstdint>
#include <vector>

namespace wvc {

using CenterlineVec = std::array<double, 3>; ///< mm from voxel (0,0,0) along the grid axes

/// @brief The lumen grid (mask + distance in mm) and the polyline operations that need it.
///
/// Positions are in mm relative to voxel (0, 0, 0) along the grid axes (index * spacing).
class CenterlineGeometry {
public:
    CenterlineGeometry(const uint8_t* mask, const float* distanceMm, const std::array<int, 3>& dims,
                       const std::array<double, 3>& spacing);

    /// Trilinear distance to the wall (mm) at p; 0 outside the volume.
    double distanceAt(const CenterlineVec& p) const;
    /// Whether the voxel nearest to p is lumen.
    bool insideLumen(const CenterlineVec& p) const;
    /// Grid index (float) -> position, and back.
    CenterlineVec toMm(const std::array<double, 3>& index) const;
    std::array<double, 3> toIndex(const CenterlineVec& p) const;

    /// Points at equal arc-length steps from the first point; the last point is kept, so
    /// only the last step may be shorter.
    static std::vector<CenterlineVec> resample(const std::vector<CenterlineVec>& line, double step);
    /// Laplacian smoothing, ends fixed; a point inside the lumen never moves out of it.
    void smooth(std::vector<CenterlineVec>& line, int iterations) const;
    /// Moves each point inside the lumen, within its normal plane, up the distance field to
    /// the local ridge (at most maxShiftMm).
    void recentre(std::vector<CenterlineVec>& line, double maxShiftMm) const;
    /// Drops the points at the start of a piece's path whose inscribed ball still contains
    /// the path's first point: the path then starts at the centre of the last ball that
    /// touches the end of the lumen. Keeps at least one point.
    void trimStart(std::vector<CenterlineVec>& line) const;
    /// Sum of the segment lengths.
    static double length(const std::vector<CenterlineVec>& line);
    static double distance(const CenterlineVec& a, const CenterlineVec& b);

private:
    CenterlineVec gradientAt(const CenterlineVec& p) const;

    const uint8_t* mask_;
    const float* distanceMm_;
    std::array<int, 3> dims_;
    std::array<double, 3> spacing_;
};

} // namespace wvc
