/// @file CenterlineGraph.cxx
/// @brief Voxel graph of the lumen: pieces, farthest ends, minimal centred paths.

#include "CenterlineGraph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <thread>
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
    : factor_(factor), fullDims_(dims), spacing_(spacing) {
    for (int a = 0; a < 3; ++a)
        dims_[a] = (dims[a] + factor - 1) / factor;
    nodeOfCell_.assign(size_t(dims_[0]) * dims_[1] * dims_[2], -1);
    // Slabs of cell planes on every core, each listing its nodes; numbered in grid order.
    const int threads = int(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
    std::vector<std::vector<std::pair<int32_t, double>>> slabs(static_cast<size_t>(threads));
    const auto scan = [&](int slab) {
        for (int ck = slab * dims_[2] / threads; ck < (slab + 1) * dims_[2] / threads; ++ck)
            for (int cj = 0; cj < dims_[1]; ++cj)
                for (int ci = 0; ci < dims_[0]; ++ci) {
                    const size_t corner =
                        size_t(ci) * factor +
                        size_t(fullDims_[0]) *
                            (size_t(cj) * factor + size_t(fullDims_[1]) * ck * factor);
                    if (!mask[corner])
                        continue; // most cells: not lumen
                    bool all = true;
                    double sum = 0;
                    int count = 0;
                    forCellVoxels(fullDims_, factor, ci, cj, ck, [&](size_t v) {
                        all = all && mask[v] != 0;
                        sum += distanceMm[v];
                        ++count;
                    });
                    if (all)
                        slabs[size_t(slab)].push_back(
                            {int32_t(ci + dims_[0] * (cj + dims_[1] * ck)),
                             std::max(sum / count, 1e-3)});
                }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(scan, t);
    scan(0);
    for (std::thread& t : pool)
        t.join();
    for (const auto& slab : slabs)
        for (const auto& [cell, d] : slab) {
            nodeOfCell_[size_t(cell)] = int32_t(cellOfNode_.size());
            cellOfNode_.push_back(cell);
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
                             const Progress& progress, const std::vector<int>* step,
                             const std::vector<int>& sources) const {
    cost.assign(cellOfNode_.size(), std::numeric_limits<double>::infinity());
    previous.assign(cellOfNode_.size(), -1);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    if (sources.empty()) {
        cost[size_t(source)] = 0;
        open.push({0.0, source});
    }
    for (int s : sources) {
        cost[size_t(s)] = 0;
        open.push({0.0, s});
    }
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
        const int at = step ? (*step)[size_t(node)] : 0;
        forNeighbours(node, [&](int other, double length) {
            if (step) {
                const int to = (*step)[size_t(other)];
                if (to < 0 || std::abs(to - at) > 1)
                    return;
            }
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

std::vector<int> CenterlineGraph::minimalPathAlong(int source, int target,
                                                   const std::vector<int>& step,
                                                   const Progress& progress) const {
    std::vector<double> cost;
    std::vector<int32_t> previous;
    search(source, target, centreWeight_, cost, previous, progress, &step);
    std::vector<int> path;
    if (!std::isfinite(cost[size_t(target)]))
        return path;
    for (int node = target; node >= 0; node = previous[size_t(node)]) {
        path.push_back(node);
        if (node == source)
            break;
    }
    std::reverse(path.begin(), path.end());
    return path;
}

std::vector<double> CenterlineGraph::reachWithin(const std::vector<int>& sources,
                                                 const std::vector<int>& step,
                                                 const Progress& progress) const {
    std::vector<double> cost;
    std::vector<int32_t> previous;
    search(-1, -1, reachWeight_, cost, previous, progress, &step, sources);
    return cost;
}

int CenterlineGraph::nodeAt(const std::array<double, 3>& mm) const {
    int c[3];
    for (int a = 0; a < 3; ++a) {
        const int voxel = int(std::lround(mm[size_t(a)] / spacing_[size_t(a)]));
        if (voxel < 0 || voxel >= fullDims_[size_t(a)])
            return -1;
        c[a] = voxel / factor_;
    }
    return nodeOfCell_[size_t(c[0]) + size_t(dims_[0]) * (size_t(c[1]) + size_t(dims_[1]) * c[2])];
}

long long CenterlineGraph::coveredBy(const std::vector<int>& path, const std::vector<int>& nodes,
                                     double slackMm, const Progress& progress) const {
    // Multi-source Dijkstra over mm, each path node starting at minus its reach; a node is
    // covered when its cost stays at or below zero.
    std::vector<double> cost(cellOfNode_.size(), std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    for (int p : path) {
        const double start = -(wallDistance_[size_t(p)] + slackMm);
        if (start < cost[size_t(p)]) {
            cost[size_t(p)] = start;
            open.push({start, p});
        }
    }
    size_t pops = 0;
    while (!open.empty()) {
        const auto [c, node] = open.top();
        open.pop();
        if (c > cost[size_t(node)])
            continue;
        if (++pops % kPollEvery == 0)
            progress.check();
        forNeighbours(node, [&](int other, double length) {
            const double next = c + length;
            if (next <= 0 && next < cost[size_t(other)]) {
                cost[size_t(other)] = next;
                open.push({next, other});
            }
        });
    }
    long long covered = 0;
    for (int v : nodes)
        covered += cost[size_t(v)] <= 0;
    return covered;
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
