/// @file LumenComponents.cxx
/// @brief Run-length connected-component labelling for the lumen segmentation.

#include "LumenComponents.h"

#include <algorithm>
#include <numeric>

namespace wvc {

LumenComponents::LumenComponents(const std::vector<std::uint8_t>& flags, const LumenGrid& grid,
                                 std::uint8_t bit, bool linkJ, bool linkK, int threads)
    : grid_(grid) {
    extractRuns(flags, bit, threads);
    parent_.resize(runs_.size());
    std::iota(parent_.begin(), parent_.end(), 0);
    for (int k = 0; k < grid_.nz; ++k) {
        for (int j = 0; j < grid_.ny; ++j) {
            const std::size_t row = std::size_t(k) * grid_.ny + j;
            if (linkJ && j > 0)
                linkRows(row, row - 1);
            if (linkK && k > 0)
                linkRows(row, row - grid_.ny);
        }
    }
    buildComponents();
}

void LumenComponents::extractRuns(const std::vector<std::uint8_t>& flags, std::uint8_t bit,
                                  int threads) {
    // Each thread collects the runs of its slices; concatenated afterwards in k order.
    std::vector<std::vector<Run>> perSlice(grid_.nz);
    LumenVolumeOps::parallelFor(grid_.nz, threads, [&](int k0, int k1) {
        for (int k = k0; k < k1; ++k) {
            auto& out = perSlice[k];
            for (int j = 0; j < grid_.ny; ++j) {
                const std::uint8_t* row = &flags[grid_.index(0, j, k)];
                for (int i = 0; i < grid_.nx;) {
                    if (!(row[i] & bit)) {
                        ++i;
                        continue;
                    }
                    const int i0 = i;
                    while (i < grid_.nx && (row[i] & bit))
                        ++i;
                    out.push_back({i0, i, j, k});
                }
            }
        }
    });
    rowStart_.assign(std::size_t(grid_.ny) * grid_.nz + 1, 0);
    std::size_t total = 0;
    for (const auto& s : perSlice)
        total += s.size();
    runs_.reserve(total);
    for (auto& s : perSlice) {
        for (const auto& r : s)
            ++rowStart_[std::size_t(r.k) * grid_.ny + r.j + 1];
        runs_.insert(runs_.end(), s.begin(), s.end());
        std::vector<Run>().swap(s);
    }
    for (std::size_t row = 1; row < rowStart_.size(); ++row)
        rowStart_[row] += rowStart_[row - 1];
}

int LumenComponents::find(int r) {
    while (parent_[r] != r) {
        parent_[r] = parent_[parent_[r]];
        r = parent_[r];
    }
    return r;
}

void LumenComponents::linkRows(std::size_t rowA, std::size_t rowB) {
    std::size_t a = rowStart_[rowA], aEnd = rowStart_[rowA + 1];
    std::size_t b = rowStart_[rowB], bEnd = rowStart_[rowB + 1];
    while (a < aEnd && b < bEnd) {
        const Run& ra = runs_[a];
        const Run& rb = runs_[b];
        if (ra.i0 < rb.i1 && rb.i0 < ra.i1) {
            const int x = find(int(a)), y = find(int(b));
            if (x != y)
                parent_[std::max(x, y)] = std::min(x, y);
        }
        // Advance the run that ends first; the other may still overlap the next one.
        if (ra.i1 < rb.i1)
            ++a;
        else
            ++b;
    }
}

void LumenComponents::buildComponents() {
    runComponent_.assign(runs_.size(), -1);
    std::vector<int> rootComponent(runs_.size(), -1);
    for (std::size_t r = 0; r < runs_.size(); ++r) {
        const int root = find(int(r));
        if (rootComponent[root] < 0) {
            rootComponent[root] = int(components_.size());
            Component c;
            c.lo = {runs_[r].i0, runs_[r].j, runs_[r].k};
            c.hi = c.lo;
            components_.push_back(c);
        }
        const int id = rootComponent[root];
        runComponent_[r] = id;
        Component& c = components_[id];
        const Run& run = runs_[r];
        c.voxels += run.i1 - run.i0;
        c.lo = {std::min(c.lo[0], run.i0), std::min(c.lo[1], run.j), std::min(c.lo[2], run.k)};
        c.hi = {std::max(c.hi[0], run.i1 - 1), std::max(c.hi[1], run.j), std::max(c.hi[2], run.k)};
    }
    const std::array<int, 3> last = {grid_.nx - 1, grid_.ny - 1, grid_.nz - 1};
    for (auto& c : components_)
        for (int a = 0; a < 3; ++a) {
            c.touches[2 * a] = c.lo[a] == 0;
            c.touches[2 * a + 1] = c.hi[a] == last[a];
        }
    std::vector<int>().swap(parent_);
}

void LumenComponents::paint(std::vector<std::uint8_t>& flags, const std::vector<char>& keep,
                            std::uint8_t bit) const {
    for (std::size_t r = 0; r < runs_.size(); ++r) {
        if (!keep[runComponent_[r]])
            continue;
        const Run& run = runs_[r];
        std::uint8_t* row = &flags[grid_.index(0, run.j, run.k)];
        for (int i = run.i0; i < run.i1; ++i)
            row[i] |= bit;
    }
}

std::vector<long long> LumenComponents::countWith(const std::vector<std::uint8_t>& flags,
                                                  std::uint8_t probeBit) const {
    std::vector<long long> counts(components_.size(), 0);
    for (std::size_t r = 0; r < runs_.size(); ++r) {
        const Run& run = runs_[r];
        const std::uint8_t* row = &flags[grid_.index(0, run.j, run.k)];
        long long n = 0;
        for (int i = run.i0; i < run.i1; ++i)
            n += (row[i] & probeBit) != 0;
        counts[runComponent_[r]] += n;
    }
    return counts;
}

} // namespace wvc
