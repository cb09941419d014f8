#pragma once
/// @file CenterlineCacheEntries.h
/// @brief Private to the centerline code: what CenterlineCache keeps of each piece.

#include "wvc/study/CenterlineCache.h"

#include <array>
#include <cstdint>
#include <vector>

namespace wvc {

class CenterlineGraph;

/// @brief The pieces routed by earlier extractions, each with all its route depends on.
struct CenterlineCache::Entries {
    /// @brief One piece and its route, in grid cells (independent of node numbering).
    struct Piece {
        std::array<int, 3> dims{};
        std::array<double, 3> spacing{};
        int factor = 0;
        std::vector<std::int32_t> cells;     ///< the piece's nodes, in the order routed
        std::vector<float> wall;             ///< their distances to the wall
        std::vector<std::int32_t> waypoints; ///< cells of the waypoints in the piece
        std::vector<std::int32_t> route;     ///< the route's cells
        bool used = false;
    };

    /// The route (as nodes of `graph`) of the piece `nodes` with these waypoint nodes when an
    /// identical piece was routed before; empty when not.
    std::vector<int> find(const CenterlineGraph& graph, const std::vector<int>& nodes,
                          const std::vector<int>& waypoints);
    /// Keeps `route` (nodes of `graph`) for the piece.
    void keep(const CenterlineGraph& graph, const std::vector<int>& nodes,
              const std::vector<int>& waypoints, const std::vector<int>& route);
    /// Starts an extraction: counters to zero, every entry unused.
    void begin();
    /// Ends one: unused entries are dropped.
    void end();

    std::vector<Piece> pieces;
    int reused = 0, routed = 0;
};

} // namespace wvc
