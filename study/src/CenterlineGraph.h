#pragma once
/// @file CenterlineGraph.h
/// @brief Private to CenterlineExtractor: the lumen as a voxel graph for path searches.

#include "wvc/core/Progress.h"

#include <algorithm>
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
    /// Position of a node in mm from voxel (0, 0, 0) along the grid axes.
    std::array<double, 3> positionMm(int node) const {
        const std::array<double, 3> i = fullIndex(node);
        return {i[0] * spacing_[0], i[1] * spacing_[1], i[2] * spacing_[2]};
    }
    /// Mean distance to the wall over the node's cell (mm).
    float wallDistance(int node) const { return wallDistance_[size_t(node)]; }
    /// Calls fn(neighbour, mm) for each lumen node among the 26 neighbours of `node`.
    template <class Fn> void forNeighbours(int node, Fn fn) const;
    /// Minimal path (cost per mm 1 / d^3) from source to target that stays on nodes whose
    /// `step` is >= 0 and only moves between nodes whose steps differ by at most one: a path
    /// through an ordered run of cells, never across to a cell out of turn.
    std::vector<int> minimalPathAlong(int source, int target, const std::vector<int>& step,
                                      const Progress& progress) const;
    /// Reach (1 / d per mm) from `sources` over the nodes whose `step` is >= 0.
    std::vector<double> reachWithin(const std::vector<int>& sources, const std::vector<int>& step,
                                    const Progress& progress) const;
    /// The node whose cell holds the point at `mm` (from voxel 0, along the grid axes), or
    /// -1 where that cell is not a node.
    int nodeAt(const std::array<double, 3>& mm) const;
    /// Nodes of `nodes` within reach of a path: within the path node's distance to the wall
    /// plus `slackMm` (measured along the lumen, so never through a wall) of some path node.
    long long coveredBy(const std::vector<int>& path, const std::vector<int>& nodes, double slackMm,
                        const Progress& progress) const;
    /// The node's grid cell coordinates (cells of `factor` voxels).
    std::array<int, 3> nodeCoords(int node) const { return cellCoords(cellOfNode_[size_t(node)]); }
    int factor() const { return factor_; }
    /// The grid cell of a node, and the node of a grid cell (-1 where it is not lumen).
    std::int32_t cellOf(int node) const { return cellOfNode_[size_t(node)]; }
    int nodeOfCell(std::int32_t cell) const { return nodeOfCell_[size_t(cell)]; }
    const std::array<int, 3>& fullDims() const { return fullDims_; }
    const std::array<double, 3>& spacing() const { return spacing_; }
    /// Edge of a graph cell in mm (the factor times the smallest voxel spacing).
    double cellMm() const { return factor_ * std::min({spacing_[0], spacing_[1], spacing_[2]}); }

private:
    /// Dijkstra from source (until target is settled; -1: everything reachable), each mm
    /// weighed by the mean weight of its two nodes.
    void search(int source, int target, const std::vector<float>& weight, std::vector<double>& cost,
                std::vector<int32_t>& previous, const Progress& progress,
                const std::vector<int>* step = nullptr, const std::vector<int>& sources = {}) const;
    std::array<int, 3> cellCoords(int cell) const {
        const int i = cell % dims_[0];
        const int rest = cell / dims_[0];
        return {i, rest % dims_[1], rest / dims_[1]};
    }

    int factor_;
    std::array<int, 3> fullDims_;
    std::array<double, 3> spacing_;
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

template <class Fn> void CenterlineGraph::forNeighbours(int node, Fn fn) const {
    const int cell = cellOfNode_[size_t(node)];
    const std::array<int, 3> c = cellCoords(cell);
    const bool interior = c[0] > 0 && c[1] > 0 && c[2] > 0 && c[0] + 1 < dims_[0] &&
                          c[1] + 1 < dims_[1] && c[2] + 1 < dims_[2];
    for (int n = 0; n < 26; ++n) {
        if (!interior) {
            bool inside = true;
            for (int a = 0; a < 3; ++a) {
                const int x = c[a] + step_[n][a];
                inside = inside && x >= 0 && x < dims_[a];
            }
            if (!inside)
                continue;
        }
        const int32_t other = nodeOfCell_[size_t(cell + offset_[n])];
        if (other >= 0)
            fn(int(other), length_[n]);
    }
}

} // namespace wvc
