/// @file CenterlineCache.cxx
/// @brief Piece routes kept between centerline extractions, matched in full.

#include "wvc/study/CenterlineCache.h"

#include "CenterlineCacheEntries.h"
#include "CenterlineGraph.h"

#include <algorithm>

namespace wvc {

namespace {

std::vector<std::int32_t> cellsOf(const CenterlineGraph& graph, const std::vector<int>& nodes) {
    std::vector<std::int32_t> cells;
    cells.reserve(nodes.size());
    for (int v : nodes)
        cells.push_back(graph.cellOf(v));
    return cells;
}

bool samePiece(const CenterlineCache::Entries::Piece& piece, const CenterlineGraph& graph,
               const std::vector<int>& nodes, const std::vector<int>& waypoints) {
    if (piece.factor != graph.factor() || piece.dims != graph.fullDims() ||
        piece.spacing != graph.spacing() || piece.cells.size() != nodes.size() ||
        piece.waypoints.size() != waypoints.size())
        return false;
    for (size_t n = 0; n < nodes.size(); ++n)
        if (piece.cells[n] != graph.cellOf(nodes[n]) ||
            piece.wall[n] != graph.wallDistance(nodes[n]))
            return false;
    for (size_t n = 0; n < waypoints.size(); ++n)
        if (piece.waypoints[n] != graph.cellOf(waypoints[n]))
            return false;
    return true;
}

} // namespace

CenterlineCache::CenterlineCache() : entries_(std::make_unique<Entries>()) {}
CenterlineCache::~CenterlineCache() = default;

int CenterlineCache::reusedPieces() const {
    return entries_->reused;
}
int CenterlineCache::routedPieces() const {
    return entries_->routed;
}

std::vector<int> CenterlineCache::Entries::find(const CenterlineGraph& graph,
                                                const std::vector<int>& nodes,
                                                const std::vector<int>& waypoints) {
    for (Piece& piece : pieces) {
        if (!samePiece(piece, graph, nodes, waypoints))
            continue;
        std::vector<int> route;
        route.reserve(piece.route.size());
        for (std::int32_t cell : piece.route)
            route.push_back(graph.nodeOfCell(cell));
        piece.used = true;
        ++reused;
        return route;
    }
    return {};
}

void CenterlineCache::Entries::keep(const CenterlineGraph& graph, const std::vector<int>& nodes,
                                    const std::vector<int>& waypoints,
                                    const std::vector<int>& route) {
    Piece piece;
    piece.dims = graph.fullDims();
    piece.spacing = graph.spacing();
    piece.factor = graph.factor();
    piece.cells = cellsOf(graph, nodes);
    for (int v : nodes)
        piece.wall.push_back(graph.wallDistance(v));
    piece.waypoints = cellsOf(graph, waypoints);
    piece.route = cellsOf(graph, route);
    piece.used = true;
    pieces.push_back(std::move(piece));
    ++routed;
}

void CenterlineCache::Entries::begin() {
    reused = routed = 0;
    for (Piece& piece : pieces)
        piece.used = false;
}

void CenterlineCache::Entries::end() {
    pieces.erase(std::remove_if(pieces.begin(), pieces.end(),
                                [](const Piece& piece) { return !piece.used; }),
                 pieces.end());
}

} // namespace wvc
