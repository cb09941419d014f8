/// @file CellRoute.cxx
/// @brief Depth-first enumeration of simple paths with a budget.

#include "CellRoute.h"

#include <algorithm>
#include <set>

namespace wvc {

namespace {

constexpr long long kStepBudget = 4'000'000; ///< cell visits over all starts

/// @brief One enumeration: the graph, the current path and the best one so far.
class RouteSearch {
public:
    RouteSearch(const std::vector<long long>& volume, const std::vector<CellRoute::Link>& links,
                const std::vector<int>& required)
        : volume_(volume), adjacent_(volume.size()), onPath_(volume.size(), 0),
          required_(volume.size(), 0) {
        for (const CellRoute::Link& l : links) {
            adjacent_[size_t(l.a)].push_back({l.b, l.gate});
            adjacent_[size_t(l.b)].push_back({l.a, l.gate});
        }
        for (int r : required)
            if (r >= 0 && size_t(r) < required_.size() && !required_[size_t(r)]++)
                ++requiredCount_;
        // Larger neighbours first: good routes are found early, before any budget runs out.
        for (auto& list : adjacent_)
            std::sort(list.begin(), list.end(), [&](const Step& a, const Step& b) {
                return volume_[size_t(a.cell)] > volume_[size_t(b.cell)];
            });
    }

    void from(int start) {
        path_.cells.assign(1, start);
        path_.gates.clear();
        onPath_[size_t(start)] = 1;
        visit(start, volume_[size_t(start)], required_[size_t(start)] ? 1 : 0);
        onPath_[size_t(start)] = 0;
    }
    bool exhausted() const { return steps_ >= kStepBudget; }
    bool complete() const { return bestComplete_; }
    /// The kept routes, largest first, within `tolerance` of the largest.
    std::vector<CellRoute::Route> kept(double tolerance) const {
        std::vector<CellRoute::Route> out;
        for (auto it = kept_.rbegin(); it != kept_.rend(); ++it)
            if (it->rank.first == bestComplete_ &&
                double(it->rank.second) >= (1.0 - tolerance) * double(bestTotal_))
                out.push_back(it->route);
        return out;
    }
    int degree(int cell) const {
        std::vector<int> distinct;
        for (const Step& s : adjacent_[size_t(cell)])
            if (std::find(distinct.begin(), distinct.end(), s.cell) == distinct.end())
                distinct.push_back(s.cell);
        return int(distinct.size());
    }
    size_t count = 6;

private:
    /// Offers the current path: kept when it is among the `count` largest (complete
    /// routes before incomplete ones), once per direction.
    void offer(long long total, bool complete) {
        if ((complete && !bestComplete_) || (complete == bestComplete_ && total > bestTotal_)) {
            bestTotal_ = total;
            if (complete != bestComplete_)
                kept_.clear();
            bestComplete_ = complete;
        }
        if (complete != bestComplete_)
            return;
        CellRoute::Route key = path_;
        if (key.cells.back() < key.cells.front()) {
            std::reverse(key.cells.begin(), key.cells.end());
            std::reverse(key.gates.begin(), key.gates.end());
        }
        const std::pair<bool, long long> rank{complete, total};
        if (kept_.size() >= count && rank <= kept_.begin()->rank)
            return;
        for (const auto& k : kept_)
            if (k.route.cells == key.cells && k.route.gates == key.gates)
                return;
        kept_.insert({rank, key});
        if (kept_.size() > count)
            kept_.erase(kept_.begin());
    }

    void visit(int cell, long long total, int requiredSeen) {
        offer(total, requiredSeen == requiredCount_);
        for (const Step& next : adjacent_[size_t(cell)]) {
            if (onPath_[size_t(next.cell)] || ++steps_ >= kStepBudget)
                continue;
            onPath_[size_t(next.cell)] = 1;
            path_.cells.push_back(next.cell);
            path_.gates.push_back(next.gate);
            visit(next.cell, total + volume_[size_t(next.cell)],
                  requiredSeen + (required_[size_t(next.cell)] ? 1 : 0));
            path_.cells.pop_back();
            path_.gates.pop_back();
            onPath_[size_t(next.cell)] = 0;
        }
    }

    /// @brief A way out of a cell: to `cell` through `gate`.
    struct Step {
        int cell, gate;
    };
    const std::vector<long long>& volume_;
    std::vector<std::vector<Step>> adjacent_;
    std::vector<char> onPath_;
    std::vector<char> required_;
    int requiredCount_ = 0;
    CellRoute::Route path_;
    struct Ranked {
        std::pair<bool, long long> rank;
        CellRoute::Route route;
        bool operator<(const Ranked& o) const { return rank < o.rank; }
    };
    std::multiset<Ranked> kept_;
    long long bestTotal_ = -1;
    bool bestComplete_ = false;
    long long steps_ = 0;
};

} // namespace

std::vector<CellRoute::Route> CellRoute::largest(const std::vector<long long>& volume,
                                                 const std::vector<Link>& links,
                                                 const std::vector<int>& required, double tolerance,
                                                 size_t count, bool* complete) {
    if (volume.empty())
        return {};
    RouteSearch search(volume, links, required);
    search.count = count;
    // Leaves first (the ends of a tube are leaves unless a merge touches them), then the
    // rest, larger cells first in each group.
    std::vector<int> starts;
    for (int c = 0; c < int(volume.size()); ++c)
        starts.push_back(c);
    std::sort(starts.begin(), starts.end(), [&](int a, int b) {
        const bool leafA = search.degree(a) <= 1, leafB = search.degree(b) <= 1;
        return leafA != leafB ? leafA : volume[size_t(a)] > volume[size_t(b)];
    });
    for (int s : starts) {
        search.from(s);
        if (search.exhausted())
            break;
    }
    if (complete)
        *complete = search.complete();
    return search.kept(tolerance);
}

} // namespace wvc
