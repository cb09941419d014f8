#pragma once
/// @file FindingMarks.h
/// @brief Findings as the views draw them (SceneMarks), and a finding made from a camera
/// view: what the workstation and wvc-server share.

#include "wvc/findings/Finding.h"
#include "wvc/rendering/SceneMarks.h"
#include "wvc/study/Study.h"

#include <vector>

namespace wvc {

/// @brief Conversions between findings and what the views show.
class FindingMarks {
public:
    /// One marker per finding (its id as label, half its size as radius) and its ruler;
    /// `selectedId` is drawn selected.
    static SceneMarks of(const std::vector<Finding>& findings, int selectedId = 0);
    /// The camera record of `state` on `study`'s path (state and pose).
    static FindingCamera cameraOf(const Study& study, const NavigationState& state);
    /// A bookmark finding for the view `state` shows: at the camera's focal point direction,
    /// 10 mm ahead of the eye (the view's centre), with the camera recorded, the segment
    /// estimated from the centerline position, `source` and `note`.
    static Finding bookmark(const Study& study, const NavigationState& state,
                            const std::string& source, const std::string& note);
};

} // namespace wvc
