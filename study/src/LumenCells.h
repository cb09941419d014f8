#pragma once
/// @file LumenCells.h
/// @brief Private to CenterlineExtractor: one lumen piece cut into cells, the basins of the
/// distance field's prominent maxima, and the saddles between them.

#include "CenterlineGraph.h"

#include <vector>

namespace wvc {

/// @brief A piece of lumen as a graph of cells.
///
/// A tube is a chain of cells (haustra between folds); two loops whose lumens merge where
/// they press against each other meet at a saddle between their cells, which closes a cycle
/// in the chain. Two cells may meet in more than one place (a loop's apex and, further
/// down, the merge of its two limbs): each place is a gate of its own. The cells are the
/// superlevel-set components of the distance to the wall, merged while a maximum is not prominent:
/// a maximum whose height over the saddle joining it to a higher one is under max(absoluteMm,
/// relative * its height) is noise or a shallow fold and joins the higher maximum's cell.
class LumenCells {
public:
    /// @brief Two cells meeting at a saddle of the distance field (mm).
    struct Saddle {
        int a = 0, b = 0;
        float heightMm = 0;
        int node = -1; ///< where the two cells meet highest (a node of one of them)
    };
    /// @brief One connected patch of the boundary between two cells.
    struct Gate {
        int a = 0, b = 0;       ///< the cells, a < b
        float heightMm = 0;     ///< highest distance to the wall across the patch
        int port = -1;          ///< the node where it is highest
        std::vector<int> nodes; ///< the patch's nodes, on both sides
    };

    /// Cells of the piece `nodes` of `graph`.
    LumenCells(const CenterlineGraph& graph, const std::vector<int>& nodes, double absoluteMm,
               double relative);

    int cellCount() const { return int(volume_.size()); }
    /// Cell of each graph node (-1 for the nodes outside the piece).
    const std::vector<int>& cellOfNode() const { return cellOfNode_; }
    /// Nodes per cell.
    const std::vector<long long>& volume() const { return volume_; }
    /// Highest node of each cell.
    const std::vector<int>& peak() const { return peak_; }
    /// Every gate between two cells.
    const std::vector<Gate>& gates() const { return gates_; }

private:
    int find(int cell);
    void findGates(const CenterlineGraph& graph, const std::vector<int>& nodes);

    std::vector<int> cellOfNode_;
    std::vector<int> parent_;
    std::vector<long long> volume_;
    std::vector<int> peak_;
    std::vector<Gate> gates_;
};

} // namespace wvc
