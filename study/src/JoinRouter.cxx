/// @file JoinRouter.cxx
/// @brief Dijkstra on a subsampled box around the join's ends.

#include "JoinRouter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <queue>

namespace wvc {

namespace {

constexpr double kGridMm = 2.0;       ///< search grid step (at least one voxel)
constexpr double kNodesAcross = 60;   ///< a long join's grid: this many steps along its chord
constexpr double kMarginMm = 30.0;    ///< box margin around the two ends...
constexpr double kMarginShare = 0.75; ///< ... or this share of their distance, if more
constexpr double kMaxNodes = 3.0e5;   ///< the search grid's nodes at most
constexpr double kFluidHu = 200, kTissueHu = -50, kFatHu = -500, kBoneHu = 1300;
/// Off the smooth curve by this much (or by this share of the chord, for long joins whose
/// ends say less about their middle) the cost doubles; it never grows more: the curve is a
/// guess, what the voxels show outweighs it.
constexpr double kCurveMm = 12.0, kCurveShare = 0.25;
constexpr double kEndLumenMm = 40.0;  ///< the joined pieces' lumen this near the ends is theirs
constexpr double kCordMm = 6.0;       ///< a cord's fat is looked for this far around it
constexpr int kSmoothIterations = 40; ///< [1 2 1] passes over the 1 mm join

/// Samples (1 mm apart) of the cubic Hermite curve from a to b with end tangents along da
/// and db, each scaled to the chord's length.
std::vector<CenterlineVec> hermite(const CenterlineVec& a, const CenterlineVec& da,
                                   const CenterlineVec& b, const CenterlineVec& db) {
    const double chord = CenterlineGeometry::distance(a, b);
    const auto unit = [&](const CenterlineVec& d) {
        const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        CenterlineVec out{};
        for (int k = 0; k < 3; ++k)
            out[size_t(k)] = n > 1e-9 ? d[size_t(k)] / n * chord : (b[size_t(k)] - a[size_t(k)]);
        return out;
    };
    const CenterlineVec ma = unit(da), mb = unit(db);
    const int n = std::max(2, int(std::ceil(1.5 * chord)));
    std::vector<CenterlineVec> curve;
    for (int i = 0; i <= n; ++i) {
        const double t = double(i) / n, t2 = t * t, t3 = t2 * t;
        const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2,
                     h11 = t3 - t2;
        CenterlineVec p{};
        for (int k = 0; k < 3; ++k)
            p[size_t(k)] =
                h00 * a[size_t(k)] + h10 * ma[size_t(k)] + h01 * b[size_t(k)] + h11 * mb[size_t(k)];
        curve.push_back(p);
    }
    return curve;
}

/// What a voxel on a join is; EndLumen: lumen near the join's own ends (the pieces it
/// joins, up to where they end), the rest of the lumen is Lumen.
enum class Crossing { Lumen, EndLumen, Fluid, Tissue, Cord, Fat, Gas, Bone };

Crossing classify(std::int16_t hu, bool lumen) {
    if (lumen)
        return Crossing::Lumen;
    if (hu > kBoneHu)
        return Crossing::Bone;
    if (hu > kFluidHu)
        return Crossing::Fluid;
    if (hu > kTissueHu)
        return Crossing::Tissue;
    if (hu > kFatHu)
        return Crossing::Fat;
    return Crossing::Gas;
}

double costOf(Crossing c) {
    switch (c) {
    case Crossing::Lumen:
        return 3.0; // other lumen is routed on its own: a join must not run through it
    case Crossing::EndLumen:
        return 0.05;
    case Crossing::Fluid:
        return 0.2;
    case Crossing::Tissue:
        return 2.5; // an organ, or the wall of another loop: the colon does not run there
    case Crossing::Cord:
        return 0.3;
    case Crossing::Gas:
        return 2.0;
    case Crossing::Fat:
        return 5.0;
    case Crossing::Bone:
        return 20.0;
    }
    return 1.0;
}

} // namespace

std::string LumenJoin::summary() const {
    char text[256];
    std::snprintf(text, sizeof text, "%.0f mm", lengthMm);
    std::string s = text;
    const std::pair<double, const char*> parts[] = {{fluidMm, "tagged fluid"},
                                                    {tissueMm, "soft tissue"},
                                                    {fatMm, "fat"},
                                                    {gasMm, "other gas"},
                                                    {lumenMm, "lumen"}};
    std::string list;
    for (const auto& [mm, what] : parts)
        if (mm >= 1.0) {
            std::snprintf(text, sizeof text, "%s%.0f mm %s", list.empty() ? "" : ", ", mm, what);
            list += text;
        }
    return list.empty() ? s : s + ": " + list;
}

JoinRouter::JoinRouter(const std::int16_t* hu, const std::uint8_t* lumen,
                       const std::array<int, 3>& dims, const std::array<double, 3>& spacing)
    : hu_(hu), lumen_(lumen), dims_(dims), spacing_(spacing) {}

double JoinRouter::costPerMm(std::size_t v) const {
    return costOf(classify(hu_[v], lumen_[v] != 0));
}

LumenJoin JoinRouter::straight(const CenterlineVec& from, const CenterlineVec& to) {
    LumenJoin join;
    join.path = {from, to};
    join.lengthMm = CenterlineGeometry::distance(from, to);
    join.tissueMm = join.lengthMm;
    join.cost = join.lengthMm;
    return join;
}

/// @brief The subsampled box a join is searched in: node <-> voxel <-> mm.
struct SearchBox {
    std::array<int, 3> step{}, lo{}, n{};
    std::array<int, 3> dims{};
    std::array<double, 3> spacing{};

    SearchBox(const CenterlineVec& from, const CenterlineVec& to, const std::array<int, 3>& d,
              const std::array<double, 3>& s)
        : dims(d), spacing(s) {
        // The bowel between two ends may bulge far out of their box: more room for longer
        // joins, on a grid coarse enough to hold at most kMaxNodes.
        const double chord = CenterlineGeometry::distance(from, to);
        const double margin = std::max(kMarginMm, kMarginShare * chord);
        double volume = 1.0;
        for (int a = 0; a < 3; ++a)
            volume *= std::abs(from[a] - to[a]) + 2 * margin;
        const double grid =
            std::max({kGridMm, chord / kNodesAcross, std::cbrt(volume / kMaxNodes)});
        for (int a = 0; a < 3; ++a) {
            step[a] = std::max(1, int(std::lround(grid / spacing[a])));
            const double low = std::min(from[a], to[a]) - margin;
            const double high = std::max(from[a], to[a]) + margin;
            lo[a] = std::clamp(int(std::floor(low / spacing[a])), 0, dims[a] - 1);
            const int hi = std::clamp(int(std::ceil(high / spacing[a])), 0, dims[a] - 1);
            n[a] = (hi - lo[a]) / step[a] + 1;
        }
    }
    std::size_t count() const { return std::size_t(n[0]) * n[1] * n[2]; }
    std::size_t node(int i, int j, int k) const { return (std::size_t(k) * n[1] + j) * n[0] + i; }
    std::size_t nodeOf(const CenterlineVec& p) const {
        int c[3];
        for (int a = 0; a < 3; ++a)
            c[a] = std::clamp(int(std::lround((p[a] / spacing[a] - lo[a]) / step[a])), 0, n[a] - 1);
        return node(c[0], c[1], c[2]);
    }
    void coords(std::size_t node, int c[3]) const {
        c[0] = int(node % std::size_t(n[0]));
        c[1] = int((node / std::size_t(n[0])) % std::size_t(n[1]));
        c[2] = int(node / (std::size_t(n[0]) * n[1]));
    }
    std::size_t voxel(const int c[3]) const {
        std::size_t v = 0;
        for (int a = 2; a >= 0; --a)
            v = v * std::size_t(dims[a]) + std::size_t(lo[a] + c[a] * step[a]);
        return v;
    }
    CenterlineVec mm(const int c[3]) const {
        return {(lo[0] + c[0] * step[0]) * spacing[0], (lo[1] + c[1] * step[1]) * spacing[1],
                (lo[2] + c[2] * step[2]) * spacing[2]};
    }
    double edgeMm(int dx, int dy, int dz) const {
        return std::sqrt(std::pow(dx * step[0] * spacing[0], 2) +
                         std::pow(dy * step[1] * spacing[1], 2) +
                         std::pow(dz * step[2] * spacing[2], 2));
    }
};

namespace {

/// Distance (mm, chamfer over the box's 26-neighbourhood) of every node from the curve.
std::vector<float> distanceFromCurve(const SearchBox& box,
                                     const std::vector<CenterlineVec>& curve) {
    std::vector<float> d(box.count(), std::numeric_limits<float>::infinity());
    for (const CenterlineVec& q : curve) {
        const std::size_t node = box.nodeOf(q);
        int c[3];
        box.coords(node, c);
        d[node] = std::min(d[node], float(CenterlineGeometry::distance(q, box.mm(c))));
    }
    for (int pass = 0; pass < 2; ++pass) {
        const int dir = pass == 0 ? 1 : -1;
        for (int k = pass ? box.n[2] - 1 : 0; k >= 0 && k < box.n[2]; k += dir)
            for (int j = pass ? box.n[1] - 1 : 0; j >= 0 && j < box.n[1]; j += dir)
                for (int i = pass ? box.n[0] - 1 : 0; i >= 0 && i < box.n[0]; i += dir) {
                    float& here = d[box.node(i, j, k)];
                    for (int dz = -1; dz <= 0; ++dz)
                        for (int dy = -1; dy <= 1; ++dy)
                            for (int dx = -1; dx <= 1; ++dx) {
                                if (dz == 0 && (dy > 0 || (dy == 0 && dx >= 0)))
                                    continue; // only neighbours visited before in this pass
                                const int x = i + dir * dx, y = j + dir * dy, z = k + dir * dz;
                                if (x < 0 || y < 0 || z < 0 || x >= box.n[0] || y >= box.n[1] ||
                                    z >= box.n[2])
                                    continue;
                                here = std::min(here, d[box.node(x, y, z)] +
                                                          float(box.edgeMm(dx, dy, dz)));
                            }
                }
    }
    return d;
}

} // namespace

namespace {

/// The grid path resampled at 1 mm and smoothed (ends fixed): a join is a gentle curve, not
/// the search grid's staircase.
std::vector<CenterlineVec> smoothed(const std::vector<CenterlineVec>& path) {
    std::vector<CenterlineVec> line = CenterlineGeometry::resample(path, 1.0);
    for (int iteration = 0; iteration < kSmoothIterations; ++iteration) {
        std::vector<CenterlineVec> next = line;
        for (std::size_t n = 1; n + 1 < line.size(); ++n)
            for (int k = 0; k < 3; ++k)
                next[n][size_t(k)] = 0.25 * line[n - 1][size_t(k)] + 0.5 * line[n][size_t(k)] +
                                     0.25 * line[n + 1][size_t(k)];
        line.swap(next);
    }
    return line;
}

} // namespace

double JoinRouter::nodeCost(const SearchBox& box, const int c[3], bool nearEnds) const {
    const std::size_t v = box.voxel(c);
    Crossing what = classify(hu_[v], lumen_[v] != 0);
    if (what == Crossing::Lumen && nearEnds)
        what = Crossing::EndLumen;
    if (what == Crossing::Tissue && embeddedInFat(v))
        what = Crossing::Cord;
    return costOf(what);
}

bool JoinRouter::embeddedInFat(std::size_t v) const {
    // A cord of soft tissue in fat (a collapsed segment's walls pressed together in their
    // pericolic fat): kCordMm away, at least half of the 26 directions land in fat.
    const int i = int(v % std::size_t(dims_[0]));
    const int j = int((v / std::size_t(dims_[0])) % std::size_t(dims_[1]));
    const int k = int(v / (std::size_t(dims_[0]) * dims_[1]));
    int fat = 0, seen = 0;
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                if (!dx && !dy && !dz)
                    continue;
                const double norm = std::sqrt(double(dx * dx + dy * dy + dz * dz));
                const int x = i + int(std::lround(dx * kCordMm / norm / spacing_[0]));
                const int y = j + int(std::lround(dy * kCordMm / norm / spacing_[1]));
                const int z = k + int(std::lround(dz * kCordMm / norm / spacing_[2]));
                if (x < 0 || y < 0 || z < 0 || x >= dims_[0] || y >= dims_[1] || z >= dims_[2])
                    continue;
                ++seen;
                fat += classify(hu_[(std::size_t(z) * dims_[1] + y) * dims_[0] + x], false) ==
                       Crossing::Fat;
            }
    return seen > 0 && 2 * fat >= seen;
}

LumenJoin JoinRouter::route(const CenterlineVec& from, const CenterlineVec& fromDirection,
                            const CenterlineVec& to, const CenterlineVec& toDirection) const {
    const SearchBox box(from, to, dims_, spacing_);
    const double curveMm = std::max(kCurveMm, kCurveShare * CenterlineGeometry::distance(from, to));
    const std::vector<float> off =
        distanceFromCurve(box, hermite(from, fromDirection, to, toDirection));
    // Per node, when first reached: its class's cost per mm, grown with the distance from
    // the smooth curve.
    const std::size_t count = box.count();
    std::vector<float> weights(count, -1.f);
    const auto weight = [&](std::size_t node) {
        float& w = weights[node];
        if (w < 0) {
            int c[3];
            box.coords(node, c);
            const double u = off[node] / curveMm;
            const CenterlineVec p = box.mm(c);
            const bool nearEnds = CenterlineGeometry::distance(p, from) < kEndLumenMm ||
                                  CenterlineGeometry::distance(p, to) < kEndLumenMm;
            w = float(nodeCost(box, c, nearEnds) * (1.0 + std::min(1.0, u * u)));
        }
        return w;
    };
    std::vector<float> cost(count, std::numeric_limits<float>::infinity());
    std::vector<std::int32_t> previous(count, -1);
    using Entry = std::pair<float, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    const std::size_t source = box.nodeOf(from), target = box.nodeOf(to);
    cost[source] = 0;
    open.push({0.f, source});
    while (!open.empty()) {
        const auto [c, node] = open.top();
        open.pop();
        if (c > cost[node])
            continue;
        if (node == target)
            break;
        int at[3];
        box.coords(node, at);
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int q[3] = {at[0] + dx, at[1] + dy, at[2] + dz};
                    if ((!dx && !dy && !dz) || q[0] < 0 || q[1] < 0 || q[2] < 0 ||
                        q[0] >= box.n[0] || q[1] >= box.n[1] || q[2] >= box.n[2])
                        continue;
                    const std::size_t other = box.node(q[0], q[1], q[2]);
                    const float next =
                        float(c + box.edgeMm(dx, dy, dz) * 0.5 * (weight(node) + weight(other)));
                    if (next < cost[other]) {
                        cost[other] = next;
                        previous[other] = std::int32_t(node);
                        open.push({next, other});
                    }
                }
    }
    if (!std::isfinite(cost[target]))
        return straight(from, to);
    LumenJoin join;
    join.cost = cost[target];
    std::vector<CenterlineVec> reversed{to};
    for (std::int32_t node = previous[target]; node >= 0 && std::size_t(node) != source;
         node = previous[size_t(node)]) {
        int c[3];
        box.coords(std::size_t(node), c);
        reversed.push_back(box.mm(c));
    }
    reversed.push_back(from);
    join.path = smoothed(std::vector<CenterlineVec>(reversed.rbegin(), reversed.rend()));
    account(join);
    return join;
}

void JoinRouter::account(LumenJoin& join) const {
    // Sample every segment at a quarter of the smallest voxel and add up what it crosses.
    const double sample = 0.25 * std::min({spacing_[0], spacing_[1], spacing_[2]});
    for (std::size_t s = 1; s < join.path.size(); ++s) {
        const CenterlineVec& a = join.path[s - 1];
        const CenterlineVec& b = join.path[s];
        const double length = CenterlineGeometry::distance(a, b);
        const int parts = std::max(1, int(std::ceil(length / sample)));
        for (int k = 0; k < parts; ++k) {
            const double t = (k + 0.5) / parts;
            std::size_t v = 0;
            for (int d = 2; d >= 0; --d) {
                const int i = std::clamp(int(std::lround((a[d] + t * (b[d] - a[d])) / spacing_[d])),
                                         0, dims_[d] - 1);
                v = v * std::size_t(dims_[d]) + std::size_t(i);
            }
            const double mm = length / parts;
            switch (classify(hu_[v], lumen_[v] != 0)) {
            case Crossing::Lumen:
            case Crossing::EndLumen:
                join.lumenMm += mm;
                break;
            case Crossing::Fluid:
            case Crossing::Bone:
                join.fluidMm += mm;
                break;
            case Crossing::Tissue:
            case Crossing::Cord:
                join.tissueMm += mm;
                break;
            case Crossing::Fat:
                join.fatMm += mm;
                break;
            case Crossing::Gas:
                join.gasMm += mm;
                break;
            }
        }
        join.lengthMm += length;
    }
}

} // namespace wvc
