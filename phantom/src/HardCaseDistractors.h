#pragma once
/// @file HardCaseDistractors.h
/// @brief Where the hard cases' distractors go: the stomach, contrast-filled small-bowel
/// loops against the colon, the rectal catheter and the CT table.

#include "ColonAnatomy.h"

namespace wvc {

/// @brief Places the distractors of the asked hard cases into an anatomy whose path is
/// final, clear of the colon (the small-bowel loops deliberately against it), the body's
/// edge, the spine, the lungs and each other.
class HardCaseDistractors {
public:
    /// Fills a.stomach, a.contrastLoops, a.rectalTube and a.table (consumes rng).
    static void place(PhantomRandom& rng, const PhantomHardCases& hard, ColonAnatomy& a);
};

} // namespace wvc
