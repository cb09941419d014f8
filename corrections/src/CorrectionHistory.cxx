/// @file CorrectionHistory.cxx
/// @brief Include, exclude, waypoint and undo on whole correction states.

#include "wvc/corrections/CorrectionHistory.h"

#include <algorithm>

namespace wvc {

namespace {

bool erase(std::vector<int>& ids, int id) {
    const auto it = std::find(ids.begin(), ids.end(), id);
    if (it == ids.end())
        return false;
    ids.erase(it);
    return true;
}

} // namespace

void CorrectionHistory::push(Corrections next, std::string edit) {
    states_.push_back(std::move(next));
    edits_.push_back(std::move(edit));
}

bool CorrectionHistory::include(int id) {
    Corrections next = current();
    const bool wasExcluded = erase(next.exclude, id);
    const bool added =
        std::find(next.include.begin(), next.include.end(), id) == next.include.end();
    if (added)
        next.include.push_back(id);
    if (!wasExcluded && !added)
        return false;
    push(std::move(next), "include region " + std::to_string(id));
    return true;
}

bool CorrectionHistory::exclude(int id) {
    Corrections next = current();
    const bool wasIncluded = erase(next.include, id);
    const bool added =
        std::find(next.exclude.begin(), next.exclude.end(), id) == next.exclude.end();
    if (added)
        next.exclude.push_back(id);
    if (!wasIncluded && !added)
        return false;
    push(std::move(next), "exclude region " + std::to_string(id));
    return true;
}

void CorrectionHistory::addWaypoint(const std::array<double, 3>& mm) {
    Corrections next = current();
    next.waypointsMm.push_back(mm);
    std::string edit = "add waypoint " + std::to_string(next.waypointsMm.size());
    push(std::move(next), std::move(edit));
}

bool CorrectionHistory::clearWaypoints() {
    if (current().waypointsMm.empty())
        return false;
    Corrections next = current();
    next.waypointsMm.clear();
    push(std::move(next), "clear waypoints");
    return true;
}

bool CorrectionHistory::undo() {
    if (!canUndo())
        return false;
    states_.pop_back();
    edits_.pop_back();
    return true;
}

} // namespace wvc
