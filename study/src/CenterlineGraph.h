#pragma once
/// @file CenterlineGraph.h
/// @brief Private to CenterlineExtractor: the lumen as a voxel graph for path searches.

#include "wvc/core/Progress.h"

#include <array>
#include <cstdint>
#include <vector>

namespace wvc {

/// @brief Lumen voxels (or 2x2x2 cells of them) as graph nodes, 26-neighbourhood edges.
///
/// With factor 2 a cell is a node only when all its voxels are lumen, so two nodes are
/// adjacent only when their voxels touch: coarsening never merges lumen pieces.
class CenterlineGraph {
public:
    /// mask and distanceMm on the full grid (i fastest); factor 1 or 2.
    CenterlineGraph(const uint8_t* mask, const float* distanceMm, const std::array<int, 3>& dims,
                    const std::array<double, 3>& spacing, int factor);

    int nodeCount() const { return int(cellOfNode_.size()); }
    /// Connected pieces, largest first, each a list of node ids.
    std::vector<std::vector<int>> components(const Progress& progress) const;
    /// Reach from source over its piece: the minimal path cost with 1 / d per mm, which
    /// follows the tube rather than the shortcuts where two loops touch through a narrow
    /// contact. Returns the most central node (largest distance to the wall) among those
    /// within one cell (at the wall's cost) of the farthest.
    int farthestEnd(int source, const Progress& progress) const;
    /// Minimal path from source to target, cost per mm 1 / d^3 (d: distance to the wall in
    /// mm). Nodes from source to target.
    std::vector<int> minimalPath(int source, int target, const Progress& progress) const;
    /// Position of a node on the full grid, in voxel indices (the centre of its cell).
    std::array<double, 3> fullIndex(int node) const;

private:
    template <class Fn> void forNeighbours(int node, Fn fn) const;
    /// Dijkstra from source (until target is settled; -1: everything reachable), each mm
    /// weighed by the mean weight of its two nodes.
    void search(int source, int target, const std::vector<float>& weight, std::vector<double>& cost,
                std::vector<int32_t>& previous, const Progress& progress) const;
    std::array<int, 3> cellCoords(int cell) const;

    int factor_;
    std::array<int, 3> fullDims_;
    std::array<int, 3> dims_;         ///< cells per axis
    std::vector<int32_t> nodeOfCell_; ///< -1 where the cell is not lumen
    std::vector<int32_t> cellOfNode_; ///< cell index of each node
    std::vector<float> reachWeight_;  ///< 1 / d per mm: finding the ends
    std::vector<float> centreWeight_; ///< 1 / d^3 per mm: the centred path
    std::vector<float> wallDistance_; ///< mean distance to the wall over the cell, mm
    std::array<int, 26> offset_{};    ///< cell index offset of each neighbour
    std::array<double, 26> length_{}; ///< mm to each neighbour
    std::array<std::array<int, 3>, 26> step_{};
};

} // namespace wvc
