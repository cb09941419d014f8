/// @file CenterlineGraph.cxx
/// @brief Voxel graph of the lumen: pieces, farthest ends, minimal centred paths.

#include "CenterlineGraph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace wvc {
namespace {

constexpr int kPollEvery = 1 << 16; ///< nodes between cancellation checks

/// Visits the full-grid voxels of cell (ci, cj, ck): fn(voxel index, i, j, k).
template <class Fn>
void forCellVoxels(const std::array<int, 3>& full, int factor, int ci, int cj, int ck, Fn fn) {
    for (int k = ck * factor; k < std::min(full[2], (ck + 1) * factor); ++k)
        for (int j = cj * factor; j < std::min(full[1], (cj + 1) * factor); ++j)
            for (int i = ci * factor; i < std::min(full[0], (ci + 1) * factor); ++i)
                fn(size_t(i) + size_t(full[0]) * (size_t(j) + size_t(full[1]) * k));
}

} // namespace

CenterlineGraph::CenterlineGraph(const uint8_t* mask, const float* distanceMm,
                                 const std::array<int, 3>& dims,
                                 const std::array<double, 3>& spacing, int factor)
    : factor_(factor), fullDims_(dims) {
    for (int a = 0; a < 3; ++a)
        dims_[a] = (dims[a] + factor - 1) / factor;
    nodeOfCell_.assign(size_t(dims_[0]) * dims_[1] * dims_[2], -1);
    for (int ck = 0; ck < dims_[2]; ++ck)
        for (int cj = 0; cj < dims_[1]; ++cj)
            for (int ci = 0; ci < dims_[0]; ++ci) {
                bool all = true;
                double sum = 0;
                int count = 0;
                forCellVoxels(fullDims_, factor, ci, cj, ck, [&](size_t v) {
                    all = all && mask[v] != 0;
                    sum += distanceMm[v];
                    ++count;
                });
                if (!all)
                    continue;
                const size_t cell = size_t(ci) + size_t(dims_[0]) * (cj + size_t(dims_[1]) * ck);
                nodeOfCell_[cell] = int32_t(cellOfNode_.size());
                cellOfNode_.push_back(int32_t(cell));
                const double d = std::max(sum / count, 1e-3);
                wallDistance_.push_back(float(d));
                reachWeight_.push_back(float(1.0 / d));
                centreWeight_.push_back(float(1.0 / (d * d * d)));
            }
    int n = 0;
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                if (!dx && !dy && !dz)
                    continue;
                step_[n] = {dx, dy, dz};
                offset_[n] = dx + dims_[0] * (dy + dims_[1] * dz);
                length_[n] = factor * std::sqrt(dx * dx * spacing[0] * spacing[0] +
                                                dy * dy * spacing[1] * spacing[1] +
                                                dz * dz * spacing[2] * spacing[2]);
                ++n;
            }
}

std::array<int, 3> CenterlineGraph::cellCoords(int cell) const {
    const int i = cell % dims_[0];
    const int rest = cell / dims_[0];
    return {i, rest % dims_[1], rest / dims_[1]};
}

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

std::vector<std::vector<int>> CenterlineGraph::components(const Progress& progress) const {
    std::vector<char> seen(cellOfNode_.size(), 0);
    std::vector<std::vector<int>> pieces;
    for (int start = 0; start < nodeCount(); ++start) {
        if (seen[size_t(start)])
            continue;
        std::vector<int> piece{start};
        seen[size_t(start)] = 1;
        for (size_t head = 0; head < piece.size(); ++head) {
            if (head % kPollEvery == 0)
                progress.check();
            forNeighbours(piece[head], [&](int other, double) {
                if (!seen[size_t(other)]) {
                    seen[size_t(other)] = 1;
                    piece.push_back(other);
                }
            });
        }
        pieces.push_back(std::move(piece));
    }
    std::stable_sort(pieces.begin(), pieces.end(),
                     [](const auto& a, const auto& b) { return a.size() > b.size(); });
    return pieces;
}

void CenterlineGraph::search(int source, int target, const std::vector<float>& weight,
                             std::vector<double>& cost, std::vector<int32_t>& previous,
                             const Progress& progress) const {
    cost.assign(cellOfNode_.size(), std::numeric_limits<double>::infinity());
    previous.assign(cellOfNode_.size(), -1);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    cost[size_t(source)] = 0;
    open.push({0.0, source});
    size_t pops = 0;
    while (!open.empty()) {
        const auto [c, node] = open.top();
        open.pop();
        if (c > cost[size_t(node)])
            continue;
        if (node == target)
            break;
        if (++pops % kPollEvery == 0)
            progress.check();
        const double here = weight[size_t(node)];
        forNeighbours(node, [&](int other, double length) {
            const double next = c + length * 0.5 * (here + weight[size_t(other)]);
            if (next < cost[size_t(other)]) {
                cost[size_t(other)] = next;
                previous[size_t(other)] = node;
                open.push({next, other});
            }
        });
    }
}

int CenterlineGraph::farthestEnd(int source, const Progress& progress) const {
    std::vector<double> geodesic;
    std::vector<int32_t> previous;
    search(source, -1, reachWeight_, geodesic, previous, progress);
    double far = 0;
    for (double g : geodesic)
        if (std::isfinite(g))
            far = std::max(far, g);
    // Among the nodes within a cell of the farthest, the most central one.
    const double cell = 1.0; // one step at one step from the wall, in reach units
    int best = source;
    for (size_t n = 0; n < geodesic.size(); ++n)
        if (std::isfinite(geodesic[n]) && geodesic[n] >= far - cell &&
            (best == source || wallDistance_[n] > wallDistance_[size_t(best)]))
            best = int(n);
    return best;
}

std::vector<int> CenterlineGraph::minimalPath(int source, int target,
                                              const Progress& progress) const {
    std::vector<double> cost;
    std::vector<int32_t> previous;
    search(source, target, centreWeight_, cost, previous, progress);
    std::vector<int> path;
    for (int node = target; node >= 0; node = previous[size_t(node)]) {
        path.push_back(node);
        if (node == source)
            break;
    }
    std::reverse(path.begin(), path.end());
    return path;
}

std::array<double, 3> CenterlineGraph::fullIndex(int node) const {
    const std::array<int, 3> c = cellCoords(cellOfNode_[size_t(node)]);
    std::array<double, 3> index{};
    for (int a = 0; a < 3; ++a) {
        const int first = c[a] * factor_;
        const int last = std::min(fullDims_[a], first + factor_) - 1;
        index[a] = 0.5 * (first + last);
    }
    return index;
}

} // namespace wvc
