/// @file LumenEditor.cxx
/// @brief Included regions (grown into the wall's edge) in, excluded ones (with their shell) out.

#include "LumenEditor.h"

#include <vtkImageData.h>

#include <algorithm>

namespace wvc {

LumenEditor::LumenEditor(const Study& study, vtkImageData* lumen,
                         const CorrectionsApplier::Options& o)
    : o_(o) {
    lumen->GetDimensions(n_);
    mask_ = static_cast<std::uint8_t*>(lumen->GetScalarPointer());
    hu_ = static_cast<const std::int16_t*>(study.ct->GetScalarPointer());
    ids_ = study.regions ? static_cast<const std::uint16_t*>(study.regions->GetScalarPointer())
                         : nullptr;
}

void LumenEditor::apply(const std::vector<std::uint8_t>& what, CorrectionOutcome& outcome) {
    if (!ids_)
        return;
    int lo[3] = {n_[0], n_[1], n_[2]}, hi[3] = {-1, -1, -1};
    for (int k = 0; k < n_[2]; ++k)
        for (int j = 0; j < n_[1]; ++j) {
            const std::size_t row = (std::size_t(k) * n_[1] + j) * n_[0];
            for (int i = 0; i < n_[0]; ++i) {
                const std::uint16_t id = ids_[row + size_t(i)];
                if (!id || !what[id])
                    continue;
                const std::size_t v = row + size_t(i);
                if (what[id] == 1 && !mask_[v])
                    mask_[v] = 1, ++outcome.voxelsAdded;
                else if (what[id] == 2 && mask_[v])
                    mask_[v] = 0, ++outcome.voxelsRemoved;
                const int c[3] = {i, j, k};
                for (int a = 0; a < 3; ++a)
                    lo[a] = std::min(lo[a], c[a]), hi[a] = std::max(hi[a], c[a]);
            }
        }
    if (hi[0] < 0)
        return;
    for (int a = 0; a < 3; ++a) {
        lo_[a] = std::max(0, lo[a] - o_.growVoxels);
        hi_[a] = std::min(n_[a] - 1, hi[a] + o_.growVoxels);
        box_[a] = hi_[a] - lo_[a] + 1;
    }
    // Marks (1 included, 2 excluded) only over the box: growth never leaves it.
    std::vector<std::uint8_t> mark(std::size_t(box_[0]) * box_[1] * box_[2], 0);
    forBox([&](std::size_t v, std::size_t local, const int*) {
        const std::uint16_t id = ids_[v];
        if (id)
            mark[local] = what[id];
    });
    for (int it = 0; it < o_.growVoxels; ++it)
        growStep(mark, outcome);
}

template <class Fn> void LumenEditor::forBox(Fn fn) const {
    std::size_t local = 0;
    for (int k = lo_[2]; k <= hi_[2]; ++k)
        for (int j = lo_[1]; j <= hi_[1]; ++j)
            for (int i = lo_[0]; i <= hi_[0]; ++i, ++local) {
                const int c[3] = {i - lo_[0], j - lo_[1], k - lo_[2]};
                fn((std::size_t(k) * n_[1] + j) * n_[0] + i, local, c);
            }
}

void LumenEditor::growStep(std::vector<std::uint8_t>& mark, CorrectionOutcome& outcome) {
    const std::size_t step[3] = {1, std::size_t(box_[0]), std::size_t(box_[0]) * box_[1]};
    std::vector<std::pair<std::size_t, std::size_t>> grown, shed; // (voxel, box index)
    forBox([&](std::size_t v, std::size_t local, const int* c) {
        if (mark[local] || ids_[v])
            return;
        std::uint8_t near = 0;
        for (int a = 0; a < 3 && near != 3; ++a) {
            if (c[a] > 0)
                near |= mark[local - step[a]];
            if (c[a] + 1 < box_[a])
                near |= mark[local + step[a]];
        }
        if ((near & 1) && !mask_[v] && hu_[v] < o_.boundaryHu)
            grown.push_back({v, local});
        else if ((near & 2) && mask_[v] && hu_[v] >= o_.gasHu)
            shed.push_back({v, local});
    });
    for (const auto& [v, local] : grown)
        mask_[v] = 1, mark[local] = 1;
    for (const auto& [v, local] : shed)
        mask_[v] = 0, mark[local] = 2;
    outcome.voxelsAdded += (long long)grown.size();
    outcome.voxelsRemoved += (long long)shed.size();
}

} // namespace wvc
