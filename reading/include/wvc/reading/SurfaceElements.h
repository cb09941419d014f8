#pragma once
/// @file SurfaceElements.h
/// @brief The colon wall as surface elements: the lumen voxels on the lumen boundary, each
/// with its share of the wall's area and its normal. Coverage and missed regions count them.

#include "wvc/reading/LumenGrid.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <mutex>
#include <vector>

namespace wvc {

/// @brief The surface elements of a lumen mask.
///
/// An element is a lumen voxel with at least one non-lumen voxel among its six face
/// neighbours inside the grid (the grid's own border is not wall) that carries a share of the
/// wall. The wall's area comes from
/// the mask's iso-surface at full resolution (blurred by 0.7 voxel, marching cubes half way, every
/// voxel): each triangle's area goes to the element nearest to it, so the elements' areas add up to
/// the wall's area without the voxel staircase's overcount (4/pi on a cylinder) and a fold's crest
/// keeps both its faces. Its normal is the area-weighted normal of those triangles, turned
/// into the lumen (where it got none: the mask's smoothed gradient, 3x3x3 Sobel-Zucker).
///
/// Elements are numbered in voxel order (k, then j, then i), so the same mask always gives
/// the same numbering (signature()). Immutable once built, apart from the neighbour lists,
/// which are built on first use (thread-safe).
class SurfaceElements {
public:
    /// Scans `grid` (whose memory must outlive this object). Throws InputError for an empty
    /// or oversized grid.
    explicit SurfaceElements(const LumenGrid& grid);

    int count() const { return static_cast<int>(voxel_.size()); }
    const LumenGrid& grid() const { return grid_; }
    /// Sum of the element areas (mm^2).
    double totalAreaMm2() const { return totalArea_; }
    /// Element at voxel (i, j, k), or -1.
    int find(int i, int j, int k) const;
    /// Voxel index of an element.
    std::array<int, 3> voxel(int element) const;
    /// World position (mm) of an element's voxel centre.
    glm::dvec3 positionMm(int element) const;
    glm::vec3 normal(int element) const { return normal_[static_cast<std::size_t>(element)]; }
    float areaMm2(int element) const { return area_[static_cast<std::size_t>(element)]; }
    /// Mean voxel edge (mm): the size an element stands for.
    double elementSizeMm() const;
    /// Whether the line from `from` to a wall point `to` (mm) runs through lumen voxels all
    /// the way to within 1.5 elements of it (the last voxel before the wall may graze its
    /// corners): nothing stands between an eye and that wall point.
    bool clearLine(const glm::dvec3& from, const glm::dvec3& to) const;

    /// The element a ray's first visible wall point belongs to: from `hitMm` (where the
    /// rendered wall became opaque along the unit direction `rayDir`), the last lumen voxel
    /// the ray crossed before it entered non-lumen voxels (marching in steps of about a third
    /// of a voxel, at most six voxels either way), so a hit on a fold's near side is never
    /// credited to its far side (when that voxel touches the wall only at an edge or corner,
    /// its face neighbour element nearest the wall point). Then the element nearest the
    /// point where the ray entered the wall (the surface the elements' areas come from; the
    /// rendered hit may lie a fraction of a voxel off it), reached from that voxel along the
    /// wall, not beyond that point along the ray. -1 when there is none.
    int elementAtHit(const glm::dvec3& hitMm, const glm::dvec3& rayDir) const;
    /// The element nearest a point (within two voxels), or -1 (mesh vertices, overview).
    int nearestElement(const glm::dvec3& pointMm) const;

    /// The elements sharing a face, edge or corner with `element` (26-neighbourhood).
    /// Builds every element's list on the first call.
    const std::uint32_t* neighbours(int element, int& count) const;

    /// A 64-bit fingerprint of the grid size and the elements' voxels: a reading's marks
    /// belong to the mask with the same signature.
    std::uint64_t signature() const { return signature_; }

private:
    void scan();
    void findBoundaryVoxels();
    /// rowStart_ and the signature from voxel_.
    void indexRows();
    glm::vec3 maskNormal(int i, int j, int k) const;
    void buildNeighbours() const;
    /// From `q` (index coordinates of a rendered hit), marching in `step`s along the ray:
    /// the last lumen voxel `v` before the ray enters the wall, and where it enters
    /// (`entry`, index coordinates, to 1/24 voxel). False when no wall is within reach.
    bool wallEntry(glm::dvec3 q, const glm::dvec3& step, std::array<int, 3>& v,
                   glm::dvec3& entry) const;
    /// From element `e`, the nearest element to `hitMm` reached along the wall without
    /// going beyond the hit along `ray` (half an element's slack).
    int nearestAlongWall(int e, const glm::dvec3& hitMm, const glm::dvec3& ray) const;
    /// Elements of row (j, k) with i in [i0, i1]: [first, last).
    void rowRange(int j, int k, int i0, int i1, int& first, int& last) const;

    LumenGrid grid_;
    std::vector<std::uint32_t> voxel_;    ///< linear voxel index per element, ascending
    std::vector<std::uint32_t> rowStart_; ///< first element of row j + k * dims[1]
    std::vector<glm::vec3> normal_;
    std::vector<float> area_;
    double totalArea_ = 0.0;
    std::uint64_t signature_ = 0;
    mutable std::once_flag neighboursOnce_;
    mutable std::vector<std::uint32_t> neighbourStart_;
    mutable std::vector<std::uint32_t> neighbourList_;
};

} // namespace wvc
