#pragma once
/// @file TubeRasterizer.h
/// @brief Paints the colon (wall, pericolic fat, lumen air, tagged fluid, folds, polyps)
/// into axial slices of the phantom and marks the true lumen.

#include "ColonAnatomy.h"
#include "VolumeGrid.h"

#include <cstdint>
#include <vector>

namespace wvc {

/// @brief Slice-by-slice rasterizer of the colon tube. For each voxel near the tube it finds
/// the path piece with the smallest signed distance to the tube surface (distance to the
/// axis minus radius) using per-slice buckets of 2 mm axis pieces, so only voxels near the
/// tube cost anything and memory stays at one slice of scratch.
class TubeRasterizer {
public:
    TubeRasterizer(const ColonAnatomy& anatomy, const VolumeGrid& grid);
    /// Paints slice k: `ct` and `lumen` point at the slice's nx*ny values.
    void paintSlice(int k, std::int16_t* ct, std::uint8_t* lumen);

private:
    struct Piece {
        int first = 0, last = 0; ///< sample indices at the ends
        double zMin = 0, zMax = 0, reach = 0;
    };
    struct Nearest {
        float key;      ///< distance to the axis minus radius (mm)
        float rho;      ///< distance to the axis (mm)
        float s;        ///< arc length of the closest axis point
        float otherKey; ///< key of the nearest piece far along the path from this one
    };
    void scanPiece(const Piece& piece, int k);
    void classify(int index, const Vec3& p, std::int16_t& ct, std::uint8_t& lumen) const;
    double lumenRadius(const PathSample& c, double s, const Vec3& offset) const;
    bool inPolyp(const Vec3& p) const;
    /// Tagged fluid at p: under the sample's relative pool level, or under a horizontal
    /// level pool's level.
    bool inFluid(int sample, const Vec3& p, const Vec3& offset) const;

    const ColonAnatomy& anatomy_;
    VolumeGrid grid_;
    std::vector<Piece> pieces_;
    std::vector<std::vector<int>> piecesBySlice_;
    std::vector<Nearest> nearest_;
    double outerMm_ = 0;
};

} // namespace wvc
