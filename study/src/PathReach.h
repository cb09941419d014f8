#pragma once
/// @file PathReach.h
/// @brief Private to CenterlineExtractor: how much of the lumen a path's cameras reach.

#include "CenterlineGeometry.h"
#include "CenterlineGraph.h"

#include <vector>

namespace wvc {

/// @brief The fraction of the lumen within reach of a path: a lumen voxel is reached when
/// it lies within the local radius plus a slack of some camera position, measured along
/// the lumen (so never through a wall into a neighbouring loop).
class PathReach {
public:
    /// Over the graph's nodes; cameras in the graph's mm coordinates (cameras outside the
    /// lumen, on a join, reach nothing).
    static double fraction(const CenterlineGraph& graph, const std::vector<CenterlineVec>& cameras,
                           double slackMm);
};

} // namespace wvc
