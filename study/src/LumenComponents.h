#pragma once
/// @file LumenComponents.h
/// @brief Private: connected components of a binary voxel set, labelled run by run.

#include "LumenVolumeOps.h"

#include <array>
#include <cstdint>
#include <vector>

namespace wvc {

/// @brief Face-connected (6-neighbour) components of the voxels whose flags hold a bit,
/// found on runs along i with a union-find over touching runs of neighbouring rows. Memory
/// grows with the number of runs, not voxels, so it is cheap on full-size scans.
class LumenComponents {
public:
    /// One run of set voxels [i0, i1) on row (j, k).
    struct Run {
        int i0, i1, j, k;
    };
    /// Size and bounds of one component.
    struct Component {
        long long voxels = 0;
        std::array<int, 3> lo{}, hi{}; ///< inclusive voxel bounding box
        /// Whether the component reaches each face of the grid: -i, +i, -j, +j, -k, +k.
        std::array<bool, 6> touches{};
    };

    /// Labels the voxels with `flags[v] & bit`. linkJ / linkK say whether rows are joined
    /// across j and k (both for 3D; linkK off gives components within each k slice).
    LumenComponents(const std::vector<std::uint8_t>& flags, const LumenGrid& grid, std::uint8_t bit,
                    bool linkJ, bool linkK, int threads);

    const std::vector<Component>& components() const { return components_; }
    const std::vector<Run>& runs() const { return runs_; }
    /// Component index of run r.
    int componentOfRun(std::size_t r) const { return runComponent_[r]; }
    /// Sets `bit` on every voxel of the components c with keep[c] true.
    void paint(std::vector<std::uint8_t>& flags, const std::vector<char>& keep,
               std::uint8_t bit) const;
    /// For each component, how many of its voxels have `probeBit` set in flags.
    std::vector<long long> countWith(const std::vector<std::uint8_t>& flags,
                                     std::uint8_t probeBit) const;

private:
    void extractRuns(const std::vector<std::uint8_t>& flags, std::uint8_t bit, int threads);
    void linkRows(std::size_t rowA, std::size_t rowB);
    int find(int r);
    void buildComponents();

    LumenGrid grid_;
    std::vector<Run> runs_;
    std::vector<std::size_t>
        rowStart_; ///< runs of row (j,k) are [rowStart_[row], rowStart_[row+1])
    std::vector<int> parent_;
    std::vector<int> runComponent_;
    std::vector<Component> components_;
};

} // namespace wvc
