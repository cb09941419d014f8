#pragma once
/// @file UnseenWallSweep.h
/// @brief After the fly-through passes: one view after another, each the one expected to
/// show the most of the wall still unseen, until no stop is expected to show any more.

#include "wvc/reading/WallViewPlanner.h"

#include <vector>

namespace wvc {

/// @brief A greedy sweep over every unseen surface element, whatever the size of its patch.
///
/// At the start it predicts (WallViewPlanner) from which stops each unseen element is in
/// view. next() offers the stop and aim expected to show the most unseen wall (weighted by
/// the chance that a sample ray lands on each element), so the fewest frames show the most;
/// after the frame is marked, shown() drops what became seen, and drops the elements the
/// view was expected to show but did not from that stop's list (the prediction from the
/// mask was wrong there: a crease the rendered wall closes over, say), so no view is
/// offered twice for nothing and the sweep ends. Keeps a reference to the planner.
class UnseenWallSweep {
public:
    UnseenWallSweep(const WallViewPlanner& planner, const SeenMarks& marks);
    /// The next view; cameraIndex -1 when no stop is expected to show any unseen wall.
    PlannedView next(const SeenMarks& marks);
    /// Tells the sweep that `view` (from next()) was shown and `marks` now hold its marks.
    void shown(const PlannedView& view, const SeenMarks& marks);
    /// Unseen at the start and predicted in view from no stop: area (mm^2) and elements.
    double outOfViewMm2() const { return outOfViewMm2_; }
    int outOfViewCount() const { return outOfViewCount_; }

private:
    /// Recomputes the best aim of stop ordinal `s` over its still unseen elements.
    void rescore(int s, const SeenMarks& marks);

    const WallViewPlanner& planner_;
    std::vector<int> universe_;          ///< elements unseen at the start
    std::vector<bool> open_;             ///< per universe entry: still unseen
    std::vector<std::vector<int>> from_; ///< per universe entry: the stop ordinals seeing it
    std::vector<std::vector<ElementInView>> inView_; ///< per stop ordinal
    std::vector<double> score_;
    std::vector<glm::dvec3> aim_;
    std::vector<bool> dirty_;
    double outOfViewMm2_ = 0.0;
    int outOfViewCount_ = 0;
};

} // namespace wvc
