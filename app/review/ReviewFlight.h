#pragma once
/// @file ReviewFlight.h
/// @brief The headless review: flies a study's centerline with the endoscopic view forward,
/// then backward, then to every missed region, and measures what each pass showed.

#include "ReviewOptions.h"

#include "wvc/reading/StudyReading.h"
#include "wvc/rendering/StudyFrameSource.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace wvc {

/// @brief What the review measured (the content of coverage.json).
struct ReviewResult {
    double surfaceAreaMm2 = 0.0;
    std::optional<double> seenForward;     ///< after the forward pass
    std::optional<double> seenBoth;        ///< after the backward pass too
    std::optional<double> seenAfterMissed; ///< after the missed-region pass
    int forwardFrames = 0, backwardFrames = 0, missedFrames = 0;
    int sweepFrames = 0; ///< of missedFrames, those of the sweep over the rest (UnseenWallSweep)
    /// Unseen after the listed regions and predicted in view from no stop (mm^2).
    double outOfViewMm2 = 0.0;
    /// The listed missed regions (smallest diameter >= 5 mm) before the missed-region pass.
    std::vector<MissedRegion> patches;
    /// Per patch, the share of it seen after the missed-region pass (with --missed).
    std::vector<double> patchSeenAfterMissed;
    int frames() const { return forwardFrames + backwardFrames + missedFrames; }
};

/// @brief Renders the review's frames (StudyFrameSource, endoscopic view alone) into a
/// reading of its own, which starts empty and is not saved: the study folder is not touched.
class ReviewFlight {
public:
    /// Keeps a reference to `study`, which must outlive it.
    ReviewFlight(const Study& study, const ReviewOptions& options);
    /// Flies the passes the options ask for; `log` gets one line per pass.
    ReviewResult fly(const std::function<void(const std::string&)>& log);
    /// The overview (anterior view) at the review's size with the unseen wall painted.
    RgbImage overviewUnseen();

private:
    int flyPass(int direction);
    int flyMissedRegions(int frameBudget);
    /// Views of the rest of the unseen wall (UnseenWallSweep) within `frameBudget` frames.
    int flySweep(int frameBudget, ReviewResult& result,
                 const std::function<void(const std::string&)>& log);
    void render(const NavigationState& state);

    const Study& study_;
    ReviewOptions options_;
    StudyReading reading_;
    StudyFrameSource source_;
};

} // namespace wvc
