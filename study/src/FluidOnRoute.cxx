/// @file FluidOnRoute.cxx
/// @brief Flood fill of the tagged regions a join's path runs through.

#include "FluidOnRoute.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

namespace wvc {

namespace {

/// @brief Grid arithmetic of the CT.
struct RouteGrid {
    int n[3];
    std::size_t index(int i, int j, int k) const { return (std::size_t(k) * n[1] + j) * n[0] + i; }
};

/// Flood fill of the region above `fluid` HU from `seed` (6-connected) into `region`;
/// false (and nothing kept) when it grows past `maxVoxels`.
bool flood(const std::int16_t* hu, const std::uint8_t* mask, const RouteGrid& g, std::size_t seed,
           std::int16_t fluid, std::size_t maxVoxels, std::vector<std::uint8_t>& taken,
           std::vector<std::size_t>& region) {
    region.assign(1, seed);
    taken[seed] = 1;
    const std::ptrdiff_t step[3] = {1, g.n[0], std::ptrdiff_t(g.n[0]) * g.n[1]};
    for (std::size_t head = 0; head < region.size(); ++head) {
        if (region.size() > maxVoxels)
            return false;
        const std::size_t v = region[head];
        const int c[3] = {int(v % std::size_t(g.n[0])),
                          int((v / std::size_t(g.n[0])) % std::size_t(g.n[1])),
                          int(v / (std::size_t(g.n[0]) * g.n[1]))};
        for (int a = 0; a < 3; ++a)
            for (int dir : {-1, 1}) {
                if (c[a] + dir < 0 || c[a] + dir >= g.n[a])
                    continue;
                const std::size_t u = std::size_t(std::ptrdiff_t(v) + dir * step[a]);
                if (!taken[u] && !mask[u] && hu[u] > fluid) {
                    taken[u] = 1;
                    region.push_back(u);
                }
            }
    }
    return true;
}

/// Whether the join runs along the region rather than across it: its length inside the
/// region is at least half the region's extent (bounding-box diagonal).
bool alongRegion(const CenterlineJoin& join, const std::vector<std::size_t>& region,
                 const RouteGrid& g, const double* spacing) {
    int lo[3] = {g.n[0], g.n[1], g.n[2]}, hi[3] = {-1, -1, -1};
    std::vector<std::uint8_t> inside(std::size_t(g.n[0]) * g.n[1] * g.n[2], 0);
    for (std::size_t v : region) {
        inside[v] = 1;
        const int c[3] = {int(v % std::size_t(g.n[0])),
                          int((v / std::size_t(g.n[0])) % std::size_t(g.n[1])),
                          int(v / (std::size_t(g.n[0]) * g.n[1]))};
        for (int a = 0; a < 3; ++a)
            lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
    }
    double diagonal2 = 0;
    for (int a = 0; a < 3; ++a)
        diagonal2 += std::pow((hi[a] - lo[a] + 1) * spacing[a], 2);
    double within = 0;
    for (std::size_t n = 1; n < join.ijk.size(); ++n) {
        int c[3];
        double step2 = 0;
        for (int a = 0; a < 3; ++a) {
            c[a] = std::clamp(int(std::lround(join.ijk[n][size_t(a)])), 0, g.n[a] - 1);
            step2 +=
                std::pow((join.ijk[n][size_t(a)] - join.ijk[n - 1][size_t(a)]) * spacing[a], 2);
        }
        if (inside[g.index(c[0], c[1], c[2])])
            within += std::sqrt(step2);
    }
    return within >= 0.5 * std::sqrt(diagonal2);
}

/// Marks (value 2) the voxels, not lumen and not brighter than fluid, that lie within two
/// voxels of both the new region and the lumen before it: the partial-volume rim between
/// them, without which the new region would stay apart from the lumen.
long long addRim(const std::int16_t* hu, std::uint8_t* mask, const RouteGrid& g,
                 const std::vector<std::size_t>& region, std::int16_t fluid) {
    int lo[3] = {g.n[0], g.n[1], g.n[2]}, hi[3] = {-1, -1, -1};
    for (std::size_t v : region) {
        const int c[3] = {int(v % std::size_t(g.n[0])),
                          int((v / std::size_t(g.n[0])) % std::size_t(g.n[1])),
                          int(v / (std::size_t(g.n[0]) * g.n[1]))};
        for (int a = 0; a < 3; ++a)
            lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
    }
    const auto near = [&](int i, int j, int k, std::uint8_t value) {
        for (int dk = -2; dk <= 2; ++dk)
            for (int dj = -2; dj <= 2; ++dj)
                for (int di = -2; di <= 2; ++di) {
                    const int x = i + di, y = j + dj, z = k + dk;
                    if (x >= 0 && y >= 0 && z >= 0 && x < g.n[0] && y < g.n[1] && z < g.n[2] &&
                        mask[g.index(x, y, z)] == value)
                        return true;
                }
        return false;
    };
    std::vector<std::size_t> rim;
    for (int k = std::max(0, lo[2] - 2); k <= std::min(g.n[2] - 1, hi[2] + 2); ++k)
        for (int j = std::max(0, lo[1] - 2); j <= std::min(g.n[1] - 1, hi[1] + 2); ++j)
            for (int i = std::max(0, lo[0] - 2); i <= std::min(g.n[0] - 1, hi[0] + 2); ++i) {
                const std::size_t v = g.index(i, j, k);
                if (!mask[v] && hu[v] <= fluid && near(i, j, k, 2) && near(i, j, k, 1))
                    rim.push_back(v);
            }
    for (std::size_t v : rim)
        mask[v] = 2;
    return (long long)rim.size();
}

} // namespace

long long FluidOnRoute::include(vtkImageData* ct, vtkImageData* lumen,
                                const std::vector<CenterlineJoin>& joins, double fluidHu,
                                double maxMl, std::vector<std::string>& notes,
                                vtkImageData* regions, std::vector<StudyRegion>* table) {
    if (!ct || ct->GetScalarType() != VTK_SHORT)
        return 0;
    RouteGrid g;
    ct->GetDimensions(g.n);
    const double* s = ct->GetSpacing();
    const double voxelMl = s[0] * s[1] * s[2] / 1000.0;
    const auto* hu = static_cast<const std::int16_t*>(ct->GetScalarPointer());
    auto* mask = static_cast<std::uint8_t*>(lumen->GetScalarPointer());
    const auto fluid = std::int16_t(fluidHu);
    std::vector<std::uint8_t> taken(std::size_t(g.n[0]) * g.n[1] * g.n[2], 0);
    std::vector<std::size_t> region;
    long long added = 0;
    for (const CenterlineJoin& join : joins) {
        if (join.fluidMm < kMinFluidMm)
            continue;
        for (const auto& p : join.ijk) {
            int c[3];
            for (int a = 0; a < 3; ++a)
                c[a] = std::clamp(int(std::lround(p[size_t(a)])), 0, g.n[a] - 1);
            const std::size_t v = g.index(c[0], c[1], c[2]);
            if (taken[v] || mask[v] || hu[v] <= fluid)
                continue;
            if (!flood(hu, mask, g, v, fluid, std::size_t(maxMl / voxelMl), taken, region))
                continue; // larger than any pool: bone
            if (!alongRegion(join, region, g, s))
                continue; // crossed, not followed: a loop of small bowel beside the route
            for (std::size_t r : region)
                mask[r] = 2; // new, told apart from the lumen before it until the rim is in
            added += (long long)region.size() + addRim(hu, mask, g, region, fluid);
            if (regions && table && table->size() < 65535) {
                StudyRegion entry;
                entry.id = int(table->size()) + 1;
                entry.kind = "tagged fluid on the route";
                entry.kept = true;
                entry.volumeMl = double(region.size()) * voxelMl;
                const double* o = ct->GetOrigin();
                const int* e = ct->GetExtent();
                for (int a = 0; a < 3; ++a)
                    entry.centreMm[size_t(a)] = o[a] + (e[2 * a] + c[a]) * s[a];
                auto* ids = static_cast<std::uint16_t*>(regions->GetScalarPointer());
                for (std::size_t r : region)
                    ids[r] = std::uint16_t(entry.id);
                table->push_back(entry);
            }
            char text[200];
            std::snprintf(text, sizeof text,
                          "took a tagged-fluid stretch on the route between two kept segments "
                          "into the lumen (%.0f mL, no air-fluid level of its own)",
                          double(region.size()) * voxelMl);
            notes.push_back(text);
        }
    }
    if (added)
        for (std::size_t v = 0; v < taken.size(); ++v)
            mask[v] = mask[v] ? 1 : 0;
    return added;
}

} // namespace wvc
