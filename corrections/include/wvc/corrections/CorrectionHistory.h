#pragma once
/// @file CorrectionHistory.h
/// @brief The radiologist's corrections as a sequence of edits that can be undone.

#include "wvc/corrections/Corrections.h"

#include <string>
#include <vector>

namespace wvc {

/// @brief Edits of the corrections (include, exclude, waypoint), each undoable.
///
/// Including a region removes it from the excluded ones and the other way round, so the
/// last word on a region counts. The states are kept whole (they are a few ids), so undo
/// is exact.
class CorrectionHistory {
public:
    explicit CorrectionHistory(Corrections start = {}) : states_{std::move(start)} {}

    const Corrections& current() const { return states_.back(); }
    /// Takes region `id` into the lumen. False when that changes nothing.
    bool include(int id);
    /// Takes region `id` out of the lumen. False when that changes nothing.
    bool exclude(int id);
    /// Adds a point the path must pass through (mm, grid world).
    void addWaypoint(const std::array<double, 3>& mm);
    /// Removes every waypoint. False when there were none.
    bool clearWaypoints();
    bool canUndo() const { return states_.size() > 1; }
    /// Back to the state before the last edit. False when there is none.
    bool undo();
    /// What the last edit was ("include region 4"), for the Undo menu; "" when none.
    std::string lastEdit() const { return edits_.empty() ? std::string() : edits_.back(); }

private:
    void push(Corrections next, std::string edit);
    std::vector<Corrections> states_;
    std::vector<std::string> edits_;
};

} // namespace wvc
