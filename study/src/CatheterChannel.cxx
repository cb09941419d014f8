/// @file CatheterChannel.cxx
/// @brief Breadth-first from the gas at the body's edge through the thin gas.

#include "CatheterChannel.h"

#include <algorithm>

namespace wvc {

namespace {

/// @brief Voxel index arithmetic for one grid.
struct Walker {
    const LumenGrid& g;
    std::array<int, 3> dims;
    std::array<std::ptrdiff_t, 3> stride;

    explicit Walker(const LumenGrid& grid)
        : g(grid), dims{grid.nx, grid.ny, grid.nz}, stride{1, std::ptrdiff_t(grid.nx),
                                                           std::ptrdiff_t(grid.nx) * grid.ny} {}

    std::array<int, 3> coords(std::size_t v) const {
        const int i = int(v % std::size_t(g.nx));
        const std::size_t rest = v / std::size_t(g.nx);
        return {i, int(rest % std::size_t(g.ny)), int(rest / std::size_t(g.ny))};
    }
};

/// Length (voxels) of the run of `bit` through v along `axis`, counting at most `cap`.
int chord(const std::vector<std::uint8_t>& flags, const Walker& w, std::size_t v,
          const std::array<int, 3>& at, int axis, std::uint8_t bit, int cap) {
    int length = 1;
    for (int dir : {-1, 1})
        for (int k = 1; length <= cap; ++k) {
            const int c = at[size_t(axis)] + dir * k;
            if (c < 0 || c >= w.dims[size_t(axis)] ||
                !(flags[std::size_t(std::ptrdiff_t(v) + dir * k * w.stride[size_t(axis)])] & bit))
                break;
            ++length;
        }
    return length;
}

} // namespace

CatheterChannel::Result CatheterChannel::remove(std::vector<std::uint8_t>& flags,
                                                const LumenGrid& g,
                                                const std::array<double, 3>& spacing, int sliceAxis,
                                                std::uint8_t lumenBit, std::uint8_t outsideBit,
                                                double thinMm) {
    const Walker w(g);
    const int a1 = (sliceAxis + 1) % 3, a2 = (sliceAxis + 2) % 3;
    const int cap1 = int(thinMm / spacing[size_t(a1)]), cap2 = int(thinMm / spacing[size_t(a2)]);
    const auto thin = [&](std::size_t v, const std::array<int, 3>& at) {
        return chord(flags, w, v, at, a1, lumenBit, cap1) <= cap1 &&
               chord(flags, w, v, at, a2, lumenBit, cap2) <= cap2;
    };
    std::vector<std::size_t> queue;
    std::vector<char> seen(flags.size(), 0);
    for (std::size_t v = 0; v < flags.size(); ++v) {
        if (!(flags[v] & lumenBit))
            continue;
        const std::array<int, 3> at = w.coords(v);
        bool edge = false;
        for (int a = 0; a < 3 && !edge; ++a)
            for (int dir : {-1, 1}) {
                const int c = at[size_t(a)] + dir;
                if (c < 0 || c >= w.dims[size_t(a)] ||
                    (flags[std::size_t(std::ptrdiff_t(v) + dir * w.stride[size_t(a)])] &
                     outsideBit))
                    edge = true;
            }
        if (edge && thin(v, at)) {
            seen[v] = 1;
            queue.push_back(v);
        }
    }
    Result result;
    std::vector<int> depth(queue.size(), 0); // BFS layers from the body's edge
    int deepest = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const std::size_t v = queue[head];
        deepest = std::max(deepest, depth[head]);
        const std::array<int, 3> at = w.coords(v);
        for (int a = 0; a < 3; ++a)
            for (int dir : {-1, 1}) {
                const int c = at[size_t(a)] + dir;
                if (c < 0 || c >= w.dims[size_t(a)])
                    continue;
                const std::size_t u = std::size_t(std::ptrdiff_t(v) + dir * w.stride[size_t(a)]);
                if (seen[u] || !(flags[u] & lumenBit))
                    continue;
                std::array<int, 3> next = at;
                next[size_t(a)] = c;
                if (thin(u, next)) {
                    seen[u] = 1;
                    queue.push_back(u);
                    depth.push_back(depth[head] + 1);
                } else {
                    result.innerEnd = next; // the channel opens into wide gas here
                }
            }
    }
    // A catheter runs through the anal canal into the rectum: a channel shorter than that,
    // or one that opens into no wide gas, is the wall's partial volume at the skin.
    const double step = std::min({spacing[0], spacing[1], spacing[2]});
    if (deepest * step < kMinLengthMm || result.innerEnd[0] < 0)
        return Result{};
    for (std::size_t v : queue)
        flags[v] = std::uint8_t((flags[v] & ~lumenBit) | outsideBit);
    result.voxels = (long long)queue.size();
    return result;
}

} // namespace wvc
