#pragma once
/// @file ColonSegmentEstimator.h
/// @brief Which colon segment a point is in, estimated from where its nearest centerline
/// position lies along the path from the rectum to the cecum.

#include "wvc/findings/Finding.h"

#include <array>
#include <vector>

namespace wvc {

/// @brief Splits a centerline (rectum first, study world mm) into the six report segments
/// by anatomical landmarks in patient coordinates (StudyInfo::axesLps):
/// - the splenic flexure: the highest point on the patient's left (largest superior + left)
///   in the middle of the path, where the descending colon turns into the transverse;
/// - the hepatic flexure: the highest point on the right after it, where the transverse turns
///   into the ascending colon;
/// - the start of the descending colon: going back from the splenic flexure, the lowest
///   point before the path rises again (the sigmoid loop's last turn);
/// - the rectum: the first 7 % of the path's length; the cecum: the last 6 %.
/// Where the landmarks are not in order (a short or partial centerline) it falls back to
/// fractions of the length: rectum 7 %, sigmoid to 30 %, descending to 45 %, transverse to
/// 75 %, ascending to 94 %, cecum. The result is an estimate; the reader may edit it.
class ColonSegmentEstimator {
public:
    /// `axesLps`: rows are the grid's i, j, k axes in LPS (StudyInfo::axesLps).
    ColonSegmentEstimator(std::vector<std::array<double, 3>> pathMm,
                          const std::array<double, 9>& axesLps);

    /// The segment of centerline position `index` (clamped).
    ColonSegment segmentAt(int index) const;
    /// The segment of the centerline position nearest to `pointMm`.
    ColonSegment segmentOf(const std::array<double, 3>& pointMm) const;
    /// The centerline position nearest to `pointMm` (0 for an empty path).
    int nearestIndex(const std::array<double, 3>& pointMm) const;
    /// First centerline index of each segment, rectum first (the rectum's is 0).
    const std::array<int, kColonSegmentCount>& firstIndices() const { return first_; }

private:
    void byLandmarks(const std::vector<double>& arc, double total);
    void byFractions(const std::vector<double>& arc, double total);

    std::vector<std::array<double, 3>> path_;
    std::array<double, 9> axes_;
    std::array<int, kColonSegmentCount> first_{};
};

} // namespace wvc
