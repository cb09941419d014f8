/// @file LumenCells.cxx
/// @brief Basins of steepest ascent on the distance field, merged by prominence over the
/// saddles between them (highest saddle first).

#include "LumenCells.h"

#include <algorithm>
#include <map>
#include <utility>

namespace wvc {

namespace {

/// Strict order of nodes: by distance to the wall, then by index (plateaus have one way up).
bool higher(const CenterlineGraph& g, int a, int b) {
    const float da = g.wallDistance(a), db = g.wallDistance(b);
    return da > db || (da == db && a > b);
}

} // namespace

int LumenCells::find(int cell) {
    while (parent_[size_t(cell)] != cell) {
        parent_[size_t(cell)] = parent_[size_t(parent_[size_t(cell)])];
        cell = parent_[size_t(cell)];
    }
    return cell;
}

LumenCells::LumenCells(const CenterlineGraph& graph, const std::vector<int>& nodes,
                       double absoluteMm, double relative)
    : cellOfNode_(size_t(graph.nodeCount()), -1) {
    // Steepest ascent: every node points to its highest higher neighbour; maxima to none.
    std::vector<int> up(size_t(graph.nodeCount()), -1);
    for (int v : nodes) {
        int best = v;
        graph.forNeighbours(v, [&](int u, double) {
            if (higher(graph, u, best))
                best = u;
        });
        up[size_t(v)] = best == v ? -1 : best;
    }
    std::vector<int> basinOfMax(size_t(graph.nodeCount()), -1);
    std::vector<int> basin(size_t(graph.nodeCount()), -1);
    std::vector<int> trail;
    for (int v : nodes) {
        trail.clear();
        int at = v;
        while (basin[size_t(at)] < 0 && up[size_t(at)] >= 0) {
            trail.push_back(at);
            at = up[size_t(at)];
        }
        if (basin[size_t(at)] < 0) { // a maximum: a new basin
            basin[size_t(at)] = int(peak_.size());
            peak_.push_back(at);
        }
        for (int t : trail)
            basin[size_t(t)] = basin[size_t(at)];
    }
    // The highest saddle between each pair of touching basins.
    std::map<std::pair<int, int>, std::pair<float, int>> touching;
    for (int v : nodes)
        graph.forNeighbours(v, [&](int u, double) {
            const int a = basin[size_t(v)], b = basin[size_t(u)];
            if (u < v || a == b)
                return;
            const int low = higher(graph, u, v) ? v : u;
            const std::pair<float, int> h{graph.wallDistance(low), low};
            auto [it, added] = touching.insert({{std::min(a, b), std::max(a, b)}, h});
            if (!added && h.first > it->second.first)
                it->second = h;
        });
    std::vector<Saddle> order;
    for (const auto& [pair, h] : touching)
        order.push_back({pair.first, pair.second, h.first, h.second});
    std::sort(order.begin(), order.end(),
              [](const Saddle& a, const Saddle& b) { return a.heightMm > b.heightMm; });
    // Merge, highest saddle first, every maximum that is not prominent over it.
    parent_.resize(peak_.size());
    for (size_t c = 0; c < parent_.size(); ++c)
        parent_[c] = int(c);
    for (const Saddle& s : order) {
        int a = find(s.a), b = find(s.b);
        if (a == b)
            continue;
        if (higher(graph, peak_[size_t(b)], peak_[size_t(a)]))
            std::swap(a, b); // a: the higher peak
        const double low = graph.wallDistance(peak_[size_t(b)]);
        if (low - s.heightMm < std::max(absoluteMm, relative * low))
            parent_[size_t(b)] = a;
    }
    // Compact the cells; map nodes and the kept saddles onto them.
    std::vector<int> id(peak_.size(), -1);
    std::vector<int> peaks;
    for (size_t c = 0; c < peak_.size(); ++c) {
        const int r = find(int(c));
        if (id[size_t(r)] < 0) {
            id[size_t(r)] = int(volume_.size());
            volume_.push_back(0);
            peaks.push_back(peak_[size_t(r)]);
        }
    }
    for (int v : nodes) {
        const int cell = id[size_t(find(basin[size_t(v)]))];
        cellOfNode_[size_t(v)] = cell;
        ++volume_[size_t(cell)];
    }
    findGates(graph, nodes);
    peak_ = peaks;
}

void LumenCells::findGates(const CenterlineGraph& graph, const std::vector<int>& nodes) {
    // The boundary nodes of each pair of cells, then their 26-connected patches.
    std::map<std::pair<int, int>, std::vector<int>> boundary;
    for (int v : nodes) {
        const int a = cellOfNode_[size_t(v)];
        graph.forNeighbours(v, [&](int u, double) {
            const int b = cellOfNode_[size_t(u)];
            if (b >= 0 && b != a)
                boundary[{std::min(a, b), std::max(a, b)}].push_back(v);
        });
    }
    std::vector<int> mark(size_t(graph.nodeCount()), -1), done(size_t(graph.nodeCount()), -1);
    int stamp = 0;
    for (auto& [pair, list] : boundary) {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
        for (int v : list)
            mark[size_t(v)] = stamp;
        for (int seed : list) {
            if (done[size_t(seed)] == stamp)
                continue;
            Gate gate{pair.first, pair.second, -1.0f, -1, {seed}};
            done[size_t(seed)] = stamp;
            for (size_t head = 0; head < gate.nodes.size(); ++head)
                graph.forNeighbours(gate.nodes[head], [&](int u, double) {
                    if (mark[size_t(u)] == stamp && done[size_t(u)] != stamp) {
                        done[size_t(u)] = stamp;
                        gate.nodes.push_back(u);
                    }
                });
            for (int v : gate.nodes)
                if (graph.wallDistance(v) > gate.heightMm) {
                    gate.heightMm = graph.wallDistance(v);
                    gate.port = v;
                }
            gates_.push_back(std::move(gate));
        }
        ++stamp;
    }
}

} // namespace wvc
