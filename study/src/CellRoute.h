#pragma once
/// @file CellRoute.h
/// @brief Private to CenterlineExtractor: the route through a piece's cells that covers the
/// most lumen.

#include <cstddef>
#include <vector>

namespace wvc {

/// @brief The simple path through a cell graph with the largest total volume.
///
/// A colon is one unbranched tube: its cells form a chain, plus small side cells (pockets)
/// and, where loops merge, cycles. Among all simple paths the one that visits the most
/// lumen is the whole tube: around a merged loop rather than across the merge, and end to
/// end rather than into a pocket. The search enumerates simple paths depth first from
/// every cell (leaves first) under a step budget, keeping the largest.
class CellRoute {
public:
    /// @brief Adjacent cells, through one of the gates between them.
    struct Link {
        int a = 0, b = 0;
        int gate = 0;
    };
    /// @brief A route: its cells in order and the gate (link's) taken between each two.
    struct Route {
        std::vector<int> cells;
        std::vector<int> gates; ///< gates[n] joins cells[n] and cells[n + 1]
    };

    /// The routes (cells in route order) whose volume is within `tolerance` of the largest,
    /// at most `count`, largest first; a route and its reverse count once. `required`
    /// cells must all be on a route (waypoints); when no route holds them all within the
    /// budget, the largest routes found are returned anyway and `complete` (if given) is
    /// set false. Near ties are told apart by the caller (what the centred path through
    /// each actually covers: cells are coarser than the lumen's shape).
    static std::vector<Route> largest(const std::vector<long long>& volume,
                                      const std::vector<Link>& links,
                                      const std::vector<int>& required = {},
                                      double tolerance = 0.02, std::size_t count = 6,
                                      bool* complete = nullptr);
};

} // namespace wvc
