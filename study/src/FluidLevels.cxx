/// @file FluidLevels.cxx
/// @brief Votes for down, and per pool a height histogram of its gas contacts.

#include "FluidLevels.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <unordered_map>

namespace wvc {

namespace {

/// Index step of one voxel along `axis`.
std::ptrdiff_t stride(const LumenGrid& g, int axis) {
    return axis == 0 ? 1 : axis == 1 ? std::ptrdiff_t(g.nx) : std::ptrdiff_t(g.nx) * g.ny;
}

int extent(const LumenGrid& g, int axis) {
    return axis == 0 ? g.nx : axis == 1 ? g.ny : g.nz;
}

/// Whether a voxel at coordinate `at` along the axis has `gasBit` within `reach` voxels
/// towards -sign (above, when sign points down).
bool gasAbove(const std::vector<std::uint8_t>& flags, std::size_t v, int at, int n,
              std::ptrdiff_t step, int sign, std::uint8_t gasBit, int reach) {
    for (int k = 1; k <= reach; ++k) {
        const int c = at - sign * k;
        if (c < 0 || c >= n)
            return false;
        if (flags[std::size_t(std::ptrdiff_t(v) - sign * k * step)] & gasBit)
            return true;
    }
    return false;
}

/// @brief Contacts of one pool at one height.
struct HeightBin {
    long long count = 0;
    int lo[2] = {1 << 30, 1 << 30}, hi[2] = {-1, -1};
};

} // namespace

FluidLevels::Down FluidLevels::inferDown(const std::vector<std::uint8_t>& flags, const LumenGrid& g,
                                         std::uint8_t gasBit, std::uint8_t fluidBit, int reach,
                                         long long minVotes, Down fallback, int threads) {
    std::array<long long, 6> votes{};
    std::mutex merge;
    LumenVolumeOps::parallelFor(g.nz, threads, [&](int k0, int k1) {
        std::array<long long, 6> local{};
        for (int k = k0; k < k1; ++k)
            for (int j = 0; j < g.ny; ++j)
                for (int i = 0; i < g.nx; ++i) {
                    const std::size_t v = g.index(i, j, k);
                    if (!(flags[v] & fluidBit))
                        continue;
                    const int at[3] = {i, j, k};
                    for (int d = 0; d < 6; ++d) {
                        const int axis = d / 2, sign = d % 2 ? 1 : -1;
                        local[size_t(d)] += gasAbove(flags, v, at[axis], extent(g, axis),
                                                     stride(g, axis), sign, gasBit, reach);
                    }
                }
        std::lock_guard<std::mutex> lock(merge);
        for (int d = 0; d < 6; ++d)
            votes[size_t(d)] += local[size_t(d)];
    });
    const int best = int(std::max_element(votes.begin(), votes.end()) - votes.begin());
    if (votes[size_t(best)] < minVotes) {
        fallback.inferred = false;
        fallback.votes = votes[size_t(2 * fallback.axis + (fallback.sign > 0 ? 1 : 0))];
        return fallback;
    }
    return {best / 2, best % 2 ? 1 : -1, true, votes[size_t(best)]};
}

std::vector<FluidLevels::Level>
FluidLevels::levels(const LumenComponents& pools, const std::vector<std::uint8_t>& flags,
                    const LumenGrid& g, const std::array<double, 3>& spacing, std::uint8_t gasBit,
                    const Down& down, int reach) {
    const int a1 = (down.axis + 1) % 3, a2 = (down.axis + 2) % 3;
    const std::ptrdiff_t step = stride(g, down.axis);
    const int n = extent(g, down.axis);
    std::unordered_map<int, std::map<int, HeightBin>> bins;
    for (std::size_t r = 0; r < pools.runs().size(); ++r) {
        const LumenComponents::Run& run = pools.runs()[r];
        for (int i = run.i0; i < run.i1; ++i) {
            const std::size_t v = g.index(i, run.j, run.k);
            const int at[3] = {i, run.j, run.k};
            if (!gasAbove(flags, v, at[down.axis], n, step, down.sign, gasBit, reach))
                continue;
            HeightBin& bin = bins[pools.componentOfRun(r)][at[down.axis]];
            ++bin.count;
            for (int t = 0; t < 2; ++t) {
                const int c = at[t ? a2 : a1];
                bin.lo[t] = std::min(bin.lo[t], c);
                bin.hi[t] = std::max(bin.hi[t], c);
            }
        }
    }
    std::vector<Level> out(pools.components().size());
    const double face = spacing[size_t(a1)] * spacing[size_t(a2)];
    for (const auto& [component, heights] : bins) {
        // The most common height, give or take a voxel: the level.
        long long best = -1;
        HeightBin level;
        int levelHeight = -1;
        for (const auto& [h, bin] : heights) {
            HeightBin sum;
            for (int dh = -1; dh <= 1; ++dh) {
                auto it = heights.find(h + dh);
                if (it == heights.end())
                    continue;
                sum.count += it->second.count;
                for (int t = 0; t < 2; ++t) {
                    sum.lo[t] = std::min(sum.lo[t], it->second.lo[t]);
                    sum.hi[t] = std::max(sum.hi[t], it->second.hi[t]);
                }
            }
            if (sum.count > best)
                best = sum.count, level = sum, levelHeight = h;
        }
        const double e1 = (level.hi[0] - level.lo[0] + 1) * spacing[size_t(a1)];
        const double e2 = (level.hi[1] - level.lo[1] + 1) * spacing[size_t(a2)];
        out[size_t(component)] = {double(level.count) * face, std::min(e1, e2),
                                  std::max(e1, e2),           levelHeight,
                                  {level.lo[0], level.lo[1]}, {level.hi[0], level.hi[1]}};
    }
    (void)n;
    return out;
}

} // namespace wvc
