#pragma once
/// @file PieceRouter.h
/// @brief Private to CenterlineExtractor: the centred path through one lumen piece that
/// covers the most of it.

#include "CenterlineGraph.h"

#include <vector>

namespace wvc {

/// @brief Routes one lumen piece end to end through its cells (LumenCells).
///
/// Candidate routes are the simple paths through the cell graph that hold nearly the most
/// lumen (CellRoute). Of those the longest (from the far end of its first cell through the
/// saddles between its cells to the far end of its last) wins, and its centred minimal
/// path, kept to its cells in turn, is the piece's path. A merge between two loops is the
/// short way between them, the tube the long one: so the path flies around a merged loop
/// instead of across the merge, and from one end of the tube to the other.
class PieceRouter {
public:
    /// Node path of the piece `nodes`; `cellMm` is the graph's cell size. `waypoints`: nodes
    /// of the piece the path must pass through (the radiologist's): only routes through
    /// their cells are candidates, and the path runs through each node in route order.
    static std::vector<int> route(const CenterlineGraph& graph, const std::vector<int>& nodes,
                                  double cellMm, const Progress& progress,
                                  const std::vector<int>& waypoints = {});
    /// Slack of the reach: a lumen voxel is within reach of the path when it lies within the
    /// local radius plus this of a camera position (path_lumen_coverage).
    static constexpr double kReachSlackMm = 5.0;
};

} // namespace wvc
