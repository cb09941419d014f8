/// @file PieceRouter.cxx
/// @brief Candidate routes through the cells, scored by the lumen their paths reach.

#include "PieceRouter.h"

#include "CellRoute.h"
#include "LumenCells.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace wvc {

namespace {

/// A distance-field maximum is a cell of its own when it rises over the saddle to a higher
/// one by this fraction of its height (and at least kProminenceMm, or one graph cell):
/// shallow folds and voxel noise join their neighbour.
constexpr double kProminence = 0.15;
constexpr double kProminenceMm = 1.5;
/// Candidate routes: those holding at least this fraction of the largest route's lumen.
constexpr double kCandidateShare = 0.7;
constexpr std::size_t kCandidates = 16;

/// @brief Lengths of routes of cells (through the saddles between them) and their final
/// centred paths.
class RouteScorer {
public:
    RouteScorer(const CenterlineGraph& graph, const std::vector<int>& nodes,
                const LumenCells& cells, const Progress& progress)
        : graph_(graph), nodes_(nodes), cells_(cells), progress_(progress),
          step_(size_t(graph.nodeCount()), -1), members_(size_t(cells.cellCount())) {
        for (int v : nodes)
            members_[size_t(cells.cellOfNode()[size_t(v)])].push_back(v);
    }

    /// The node where a route through `cell` ends when its neighbour on the route is `next`:
    /// the one farthest (reach) from `next`, the most central of those within a node of it.
    int farEnd(int cell, int next) {
        const std::vector<int>& here = members_[size_t(cell)];
        const std::vector<int>& there = members_[size_t(next)];
        for (int v : here)
            step_[size_t(v)] = 0;
        for (int v : there)
            step_[size_t(v)] = 1;
        const std::vector<double> reach = graph_.reachWithin(there, step_, progress_);
        double far = 0;
        for (int v : here)
            if (std::isfinite(reach[size_t(v)]))
                far = std::max(far, reach[size_t(v)]);
        int best = -1;
        for (int v : here)
            if (std::isfinite(reach[size_t(v)]) && reach[size_t(v)] >= far - 1.0 &&
                (best < 0 || graph_.wallDistance(v) > graph_.wallDistance(best)))
                best = v;
        for (int v : here)
            step_[size_t(v)] = -1;
        for (int v : there)
            step_[size_t(v)] = -1;
        return best >= 0 ? best : here.front();
    }

    /// The final path: centred, through the route's cells in turn and through its gates
    /// only (the other gates between the same cells are closed), end to end, and through
    /// each waypoint in the order of its cell on the route.
    std::vector<int> finalPath(const CellRoute::Route& route, const std::vector<int>& waypoints) {
        const std::vector<int>& cells = route.cells;
        const size_t last = cells.size() - 1;
        const int start = farEnd(cells[0], cells[1]);
        const int end = farEnd(cells[last], cells[last - 1]);
        setSteps(cells);
        for (size_t n = 0; n < route.gates.size(); ++n)
            for (size_t g = 0; g < cells_.gates().size(); ++g) {
                const LumenCells::Gate& gate = cells_.gates()[g];
                const bool same = std::min(cells[n], cells[n + 1]) == gate.a &&
                                  std::max(cells[n], cells[n + 1]) == gate.b;
                if (same && int(g) != route.gates[n])
                    for (int v : gate.nodes)
                        if (v != start && v != end)
                            step_[size_t(v)] = -1;
            }
        std::vector<std::pair<int, int>> stops; // (step, node)
        for (int w : waypoints)
            if (step_[size_t(w)] >= 0)
                stops.push_back({step_[size_t(w)], w});
        std::sort(stops.begin(), stops.end());
        stops.push_back({int(last), end});
        std::vector<int> path{start};
        for (const auto& stop : stops) {
            const std::vector<int> leg =
                graph_.minimalPathAlong(path.back(), stop.second, step_, progress_);
            path.insert(path.end(), leg.begin() + (leg.empty() ? 0 : 1), leg.end());
        }
        return path;
    }

    /// Length of the route through its cells: from the far end of the first cell through
    /// the saddles between consecutive cells (where a path from cell to cell crosses) to the
    /// far end of the last. A merge between two loops is a short way round; the tube is the
    /// long one.
    double length(const CellRoute::Route& route) {
        const std::vector<int>& cells = route.cells;
        std::vector<std::array<double, 3>> stops;
        stops.push_back(graph_.positionMm(cachedFarEnd(cells[0], cells[1])));
        for (int gate : route.gates)
            stops.push_back(graph_.positionMm(cells_.gates()[size_t(gate)].port));
        stops.push_back(graph_.positionMm(cachedFarEnd(cells.back(), cells[cells.size() - 2])));
        double total = 0;
        for (size_t n = 1; n < stops.size(); ++n)
            total += std::sqrt((stops[n][0] - stops[n - 1][0]) * (stops[n][0] - stops[n - 1][0]) +
                               (stops[n][1] - stops[n - 1][1]) * (stops[n][1] - stops[n - 1][1]) +
                               (stops[n][2] - stops[n - 1][2]) * (stops[n][2] - stops[n - 1][2]));
        return total;
    }

private:
    /// Steps: the n-th cell of `cells` gets n, every other node -1.
    void setSteps(const std::vector<int>& cells) {
        std::vector<int> position(size_t(cells_.cellCount()), -1);
        for (size_t n = 0; n < cells.size(); ++n)
            position[size_t(cells[n])] = int(n);
        for (int v : nodes_)
            step_[size_t(v)] = position[size_t(cells_.cellOfNode()[size_t(v)])];
    }

    int cachedFarEnd(int cell, int next) {
        auto it = ends_.find({cell, next});
        if (it != ends_.end())
            return it->second;
        return ends_[{cell, next}] = farEnd(cell, next);
    }

    const CenterlineGraph& graph_;
    const std::vector<int>& nodes_;
    const LumenCells& cells_;
    const Progress& progress_;
    std::vector<int> step_;
    std::vector<std::vector<int>> members_; ///< nodes of each cell
    std::map<std::pair<int, int>, int> ends_;
};

} // namespace

/// The widest gate (highest saddle) between cells a and b, -1 when none.
int widestGate(const LumenCells& cells, int a, int b) {
    int best = -1;
    for (size_t g = 0; g < cells.gates().size(); ++g) {
        const LumenCells::Gate& gate = cells.gates()[g];
        if (gate.a == std::min(a, b) && gate.b == std::max(a, b) &&
            (best < 0 || gate.heightMm > cells.gates()[size_t(best)].heightMm))
            best = int(g);
    }
    return best;
}

/// The route without its pockets: a cell between two cells that meet each other through a
/// gate at least as open as the way through it is a haustral pocket or a bulge of a wide
/// lumen beside the way, not part of it. Where two loops merge the way round is the open
/// one and the merge the narrow neck, so a loop stays on the route.
CellRoute::Route withoutPockets(CellRoute::Route route, const LumenCells& cells,
                                const std::vector<int>& keep) {
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t n = 1; n + 1 < route.cells.size(); ++n) {
            const int a = route.cells[n - 1], p = route.cells[n], b = route.cells[n + 1];
            if (std::find(keep.begin(), keep.end(), p) != keep.end())
                continue;
            const int direct = widestGate(cells, a, b);
            if (direct < 0)
                continue;
            const double through = std::min(cells.gates()[size_t(route.gates[n - 1])].heightMm,
                                            cells.gates()[size_t(route.gates[n])].heightMm);
            if (cells.gates()[size_t(direct)].heightMm < through)
                continue;
            route.cells.erase(route.cells.begin() + std::ptrdiff_t(n));
            route.gates[n - 1] = direct;
            route.gates.erase(route.gates.begin() + std::ptrdiff_t(n));
            changed = true;
            break;
        }
    }
    return route;
}

/// Of routes through the same cells in the same order, the one through the most open gates
/// (highest saddles): two gates between the same cells are the tube's own way and a contact
/// with a loop beside it, and the way through the contact is the longer one, never the
/// tube's.
std::vector<CellRoute::Route> openestGates(std::vector<CellRoute::Route> routes,
                                           const LumenCells& cells) {
    const auto openness = [&](const CellRoute::Route& r) {
        double lowest = 1e30, sum = 0;
        for (int g : r.gates) {
            lowest = std::min(lowest, double(cells.gates()[size_t(g)].heightMm));
            sum += cells.gates()[size_t(g)].heightMm;
        }
        return std::make_pair(lowest, sum);
    };
    std::vector<CellRoute::Route> kept;
    for (CellRoute::Route& r : routes) {
        auto same = std::find_if(kept.begin(), kept.end(), [&](const CellRoute::Route& k) {
            return k.cells == r.cells ||
                   std::equal(k.cells.rbegin(), k.cells.rend(), r.cells.begin(), r.cells.end());
        });
        if (same == kept.end())
            kept.push_back(std::move(r));
        else if (openness(r) > openness(*same))
            *same = std::move(r);
    }
    return kept;
}

/// A route through the waypoints' cells is taken when it holds this share of the best
/// route's lumen.
constexpr double kWaypointShare = 0.9;

long long volumeOf(const CellRoute::Route& route, const LumenCells& cells) {
    long long total = 0;
    for (int c : route.cells)
        total += cells.volume()[size_t(c)];
    return total;
}

/// `path` with a detour out to each waypoint it does not pass and back, from its node
/// nearest the waypoint.
std::vector<int> withDetours(const CenterlineGraph& graph, std::vector<int> path,
                             const std::vector<int>& waypoints, const Progress& progress) {
    const auto gap = [&](int a, int b) {
        const auto p = graph.positionMm(a), q = graph.positionMm(b);
        return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
               (p[2] - q[2]) * (p[2] - q[2]);
    };
    for (int w : waypoints) {
        if (path.empty() || std::find(path.begin(), path.end(), w) != path.end())
            continue;
        size_t nearest = 0;
        for (size_t n = 1; n < path.size(); ++n)
            if (gap(path[n], w) < gap(path[nearest], w))
                nearest = n;
        std::vector<int> leg = graph.minimalPath(path[nearest], w, progress);
        if (leg.size() < 2)
            continue;
        std::vector<int> detour(leg.begin() + 1, leg.end());
        detour.insert(detour.end(), leg.rbegin() + 1, leg.rend() - 1);
        path.insert(path.begin() + std::ptrdiff_t(nearest) + 1, detour.begin(), detour.end());
    }
    return path;
}

/// The minimal path from `first` to `last` through each waypoint in turn.
std::vector<int> pathThrough(const CenterlineGraph& graph, int first, int last,
                             const std::vector<int>& waypoints, const Progress& progress) {
    std::vector<int> path{first};
    std::vector<int> stops = waypoints;
    stops.push_back(last);
    for (int stop : stops) {
        const std::vector<int> leg = graph.minimalPath(path.back(), stop, progress);
        path.insert(path.end(), leg.begin() + (leg.empty() ? 0 : 1), leg.end());
    }
    return path;
}

std::vector<int> PieceRouter::route(const CenterlineGraph& graph, const std::vector<int>& nodes,
                                    double cellMm, const Progress& progress,
                                    const std::vector<int>& waypoints) {
    const LumenCells cells(graph, nodes, std::max(kProminenceMm, cellMm), kProminence);
    std::vector<CellRoute::Link> links;
    for (size_t g = 0; g < cells.gates().size(); ++g)
        links.push_back({cells.gates()[g].a, cells.gates()[g].b, int(g)});
    std::vector<int> required;
    for (int w : waypoints)
        required.push_back(cells.cellOfNode()[size_t(w)]);
    std::sort(required.begin(), required.end());
    required.erase(std::unique(required.begin(), required.end()), required.end());
    std::vector<CellRoute::Route> routes =
        CellRoute::largest(cells.volume(), links, {}, 1.0 - kCandidateShare, kCandidates);
    bool detours = false;
    if (!required.empty() && !routes.empty()) {
        // A route through the waypoints' cells when one holds nearly as much lumen (a loop
        // the reader wants flown round); else the best route with a detour to each waypoint
        // off it and back (a dead end: a route ending there would lose the rest).
        bool complete = false;
        std::vector<CellRoute::Route> through =
            CellRoute::largest(cells.volume(), links, required, 1.0, kCandidates, &complete);
        if (complete && !through.empty() &&
            volumeOf(through.front(), cells) >= kWaypointShare * volumeOf(routes.front(), cells))
            routes = std::move(through);
        else
            detours = true;
    }
    if (routes.empty() || routes.front().cells.size() < 2) {
        const int first = graph.farthestEnd(nodes.front(), progress);
        return pathThrough(graph, first, graph.farthestEnd(first, progress), waypoints, progress);
    }
    for (CellRoute::Route& r : routes)
        r = withoutPockets(std::move(r), cells, required);
    routes = openestGates(std::move(routes), cells);
    RouteScorer scorer(graph, nodes, cells, progress);
    const CellRoute::Route* best = &routes.front();
    double bestLength = -1;
    for (const CellRoute::Route& route : routes) {
        if (route.cells.size() < 2)
            continue;
        const double length = scorer.length(route);
        if (length > bestLength) {
            bestLength = length;
            best = &route;
        }
    }
    std::vector<int> path = scorer.finalPath(*best, detours ? std::vector<int>{} : waypoints);
    return withDetours(graph, std::move(path), waypoints, progress);
}

} // namespace wvc
