#pragma once
/// @file LumenEditor.h
/// @brief Private to CorrectionsApplier: included and excluded regions edited into a lumen.

#include "wvc/corrections/CorrectionsApplier.h"

#include <cstdint>
#include <vector>

namespace wvc {

/// @brief Edits the corrected regions into a lumen mask in place.
///
/// Included regions' voxels become lumen and the lumen grows from them into the wall's edge
/// (below boundaryHu), growVoxels layers deep, as preparation grows the kept gas; excluded
/// regions' voxels leave it with the shell around them that no region holds (unless darker
/// than gasHu). Only the bounding box of the corrected regions, grown by the growth depth, is
/// visited more than once.
class LumenEditor {
public:
    LumenEditor(const Study& study, vtkImageData* lumen, const CorrectionsApplier::Options& o);

    /// Applies `what` (per region id: 1 include, 2 exclude, 0 neither); counts into `outcome`.
    void apply(const std::vector<std::uint8_t>& what, CorrectionOutcome& outcome);

private:
    /// Calls fn(voxel, index in the box, coordinates in the box) over the box.
    template <class Fn> void forBox(Fn fn) const;
    /// One layer of growth and shedding inside the box.
    void growStep(std::vector<std::uint8_t>& mark, CorrectionOutcome& outcome);

    int n_[3] = {0, 0, 0};
    int lo_[3] = {0, 0, 0}, hi_[3] = {-1, -1, -1}; ///< the corrected regions' box, grown
    int box_[3] = {0, 0, 0};                       ///< its size
    CorrectionsApplier::Options o_;
    std::uint8_t* mask_ = nullptr;
    const std::int16_t* hu_ = nullptr;
    const std::uint16_t* ids_ = nullptr;
};

} // namespace wvc
