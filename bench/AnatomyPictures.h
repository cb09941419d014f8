#pragma once
/// @file AnatomyPictures.h
/// @brief Projections of a prepared lumen beside the truth, with both paths drawn on them,
/// for looking at what preparation did on a hard case.

#include "wvc/phantom/PhantomScore.h"

#include <string>
#include <vector>

#include <vtkImageData.h>

namespace wvc::bench {

/// @brief Writes coronal and sagittal projections (PNG) of a lumen mask and the truth.
///
/// Colours: grey where both masks have lumen along the ray, red where only the truth has
/// (missed lumen), blue where only ours has (extra lumen), bright purple for distractors
/// taken as lumen, dark purple for the distractors left out; the true path green, ours yellow with
/// its first point as a white dot.
class AnatomyPictures {
public:
    /// Writes `stem`_coronal.png and `stem`_sagittal.png. `truthLumen`, `distractors` and
    /// `truePath` may be null or empty.
    static void write(const std::string& stem, vtkImageData* ours, vtkImageData* truthLumen,
                      vtkImageData* distractors, const std::vector<ScorePoint>& truePath,
                      const std::vector<ScorePoint>& ourPath);
};

} // namespace wvc::bench
