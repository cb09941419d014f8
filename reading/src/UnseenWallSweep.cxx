#include "wvc/reading/UnseenWallSweep.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <unordered_set>

namespace wvc {

UnseenWallSweep::UnseenWallSweep(const WallViewPlanner& planner, const SeenMarks& marks)
    : planner_(planner) {
    const SurfaceElements& elements = planner.elements();
    for (int e = 0; e < elements.count(); ++e)
        if (!marks.seen(e))
            universe_.push_back(e);
    open_.assign(universe_.size(), true);
    from_.resize(universe_.size());
    const int stops = planner.stopCount();
    inView_.resize(static_cast<std::size_t>(stops));
    score_.assign(static_cast<std::size_t>(stops), 0.0);
    aim_.assign(static_cast<std::size_t>(stops), glm::dvec3(0.0, 0.0, 1.0));
    dirty_.assign(static_cast<std::size_t>(stops), true);
    // Stops in order of x, so each element looks only at those within reach along x.
    std::vector<int> byX(static_cast<std::size_t>(stops));
    for (int s = 0; s < stops; ++s)
        byX[static_cast<std::size_t>(s)] = s;
    auto x = [&](int s) { return planner.camera(planner.stop(s)).x; };
    std::sort(byX.begin(), byX.end(), [&](int a, int b) { return x(a) < x(b); });
    const double reach = planner.reachMm();
    for (std::size_t u = 0; u < universe_.size(); ++u) {
        const int e = universe_[u];
        const glm::dvec3 p = elements.positionMm(e);
        auto first = std::lower_bound(byX.begin(), byX.end(), p.x - reach,
                                      [&](int s, double value) { return x(s) < value; });
        for (auto it = first; it != byX.end() && x(*it) <= p.x + reach; ++it) {
            ElementInView v;
            v.element = e;
            v.weightMm2 = planner.weightFrom(e, planner.camera(planner.stop(*it)), v.direction);
            if (v.weightMm2 > 0.0) {
                inView_[static_cast<std::size_t>(*it)].push_back(v);
                from_[u].push_back(*it);
            }
        }
        if (from_[u].empty()) {
            outOfViewMm2_ += elements.areaMm2(e);
            ++outOfViewCount_;
        }
    }
}

void UnseenWallSweep::rescore(int s, const SeenMarks& marks) {
    auto& list = inView_[static_cast<std::size_t>(s)];
    list.erase(std::remove_if(list.begin(), list.end(),
                              [&](const ElementInView& v) { return marks.seen(v.element); }),
               list.end());
    double inside = 0.0;
    aim_[static_cast<std::size_t>(s)] = planner_.bestAim(list, inside, nullptr);
    score_[static_cast<std::size_t>(s)] = inside;
    dirty_[static_cast<std::size_t>(s)] = false;
}

PlannedView UnseenWallSweep::next(const SeenMarks& marks) {
    PlannedView view;
    int best = -1;
    for (int s = 0; s < planner_.stopCount(); ++s) {
        if (dirty_[static_cast<std::size_t>(s)])
            rescore(s, marks);
        if (score_[static_cast<std::size_t>(s)] > (best < 0 ? 0.0 : score_[best]))
            best = s;
    }
    if (best < 0)
        return view;
    const glm::dvec3& eye = planner_.camera(planner_.stop(best));
    view.cameraIndex = planner_.stop(best);
    view.aimMm = eye + 10.0 * aim_[static_cast<std::size_t>(best)];
    double inside = 0.0;
    planner_.bestAim(inView_[static_cast<std::size_t>(best)], inside, &view.expected);
    view.expectedMm2 = inside;
    return view;
}

void UnseenWallSweep::shown(const PlannedView& view, const SeenMarks& marks) {
    // What became seen (by this view or any other frame): the stops that had it in view
    // score again.
    for (std::size_t u = 0; u < universe_.size(); ++u) {
        if (!open_[u] || !marks.seen(universe_[u]))
            continue;
        open_[u] = false;
        for (int s : from_[u])
            dirty_[static_cast<std::size_t>(s)] = true;
    }
    // Expected from this stop and still unseen: not expected from it again.
    int s = -1;
    for (int n = 0; n < planner_.stopCount() && s < 0; ++n)
        if (planner_.stop(n) == view.cameraIndex)
            s = n;
    if (s < 0)
        return;
    const std::unordered_set<int> expected(view.expected.begin(), view.expected.end());
    auto& list = inView_[static_cast<std::size_t>(s)];
    list.erase(std::remove_if(list.begin(), list.end(),
                              [&](const ElementInView& v) { return expected.count(v.element); }),
               list.end());
    dirty_[static_cast<std::size_t>(s)] = true;
}

} // namespace wvc
