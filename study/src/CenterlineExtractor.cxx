/// @file CenterlineExtractor.cxx
/// @brief Rectum-to-cecum centerline: per-piece minimal centred paths, chained, smoothed.

#include "wvc/study/CenterlineExtractor.h"

#include "MaskBytes.h"

#include "CenterlineCacheEntries.h"
#include "CenterlineGeometry.h"
#include "CenterlineGraph.h"
#include "JoinRouter.h"
#include "PathReach.h"
#include "PieceRouter.h"

#include "wvc/core/Error.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

namespace wvc {
namespace {

constexpr long long kMinLumenVoxels = 100;        ///< fewer: "too small"
constexpr long long kMaxSearchNodes = 750'000;    ///< lumen nodes the path search may use
constexpr long long kMaxSearchCells = 24'000'000; ///< grid cells the search graph may index
constexpr double kMinPieceFraction = 0.002;       ///< of the largest piece, else ignored
constexpr int kMinPieceNodes = 8;
constexpr size_t kMaxPieces = 32;        ///< a colon is never in more pieces; the rest is noise
constexpr double kRectumTieMm = 15.0;    ///< ends this close in height are a tie
constexpr double kHintReachMm = 60.0;    ///< a piece end this close to the rectum hint is it
constexpr double kEndDirectionMm = 20.0; ///< a piece's end direction over this length
constexpr size_t kJoinCandidates = 3;    ///< nearest free ends whose joins are compared

using Line = std::vector<CenterlineVec>;

/// Coarsening of the search grid (1 = full grid) that keeps the search fast and its index
/// small: a few seconds and under 100 MB whatever the volume.
int searchFactor(long long lumenVoxels, long long voxels) {
    int factor = 1;
    while (factor < 4 && (lumenVoxels / (factor * factor * factor) > kMaxSearchNodes ||
                          voxels / (factor * factor * factor) > kMaxSearchCells))
        ++factor;
    return factor;
}

/// Patient LPS coordinates (up to a translation) of a grid position in mm.
CenterlineVec toLps(const CenterlineVec& p, const std::array<double, 9>& axes) {
    CenterlineVec out{};
    for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c)
            out[c] += axes[size_t(3 * a + c)] * p[a];
    return out;
}

/// One end of a piece: which piece, and whether it is the piece's last point.
struct PieceEnd {
    size_t piece = 0;
    bool atBack = false;
};

/// The rectum end among every piece end: the one nearest the hint (where a catheter opens)
/// when it is within kHintReachMm, else the most inferior, near ties broken towards the
/// posterior midline. Says which in `note`.
PieceEnd rectumEnd(const std::vector<Line>& pieces, const std::array<double, 9>& axes,
                   const CenterlineVec& volumeCentre, const CenterlineVec* hint,
                   const std::string& hintReason, std::string& note) {
    if (hint) {
        double nearest = kHintReachMm;
        PieceEnd best{pieces.size(), false};
        for (size_t p = 0; p < pieces.size(); ++p)
            for (bool back : {false, true}) {
                const double d = CenterlineGeometry::distance(*hint, back ? pieces[p].back()
                                                                          : pieces[p].front());
                if (d < nearest)
                    nearest = d, best = {p, back};
            }
        if (best.piece < pieces.size()) {
            note = "rectum end: " + hintReason;
            return best;
        }
    }
    note = "rectum end: the most inferior end of the colon, near ties to the posterior midline";
    std::vector<std::pair<PieceEnd, CenterlineVec>> ends;
    for (size_t p = 0; p < pieces.size(); ++p) {
        ends.push_back({{p, false}, toLps(pieces[p].front(), axes)});
        ends.push_back({{p, true}, toLps(pieces[p].back(), axes)});
    }
    const CenterlineVec centre = toLps(volumeCentre, axes);
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& e : ends)
        lowest = std::min(lowest, e.second[2]);
    PieceEnd best{};
    double bestScore = -std::numeric_limits<double>::infinity();
    for (const auto& [end, lps] : ends) {
        if (lps[2] > lowest + kRectumTieMm)
            continue;
        const double score = lps[1] - std::abs(lps[0] - centre[0]) - (lps[2] - lowest);
        if (score > bestScore) {
            bestScore = score;
            best = end;
        }
    }
    return best;
}

/// The direction a line leaves by at its back (atBack) or enters by at its front, from
/// the point about kEndDirectionMm along it.
CenterlineVec direction(const Line& line, bool atBack) {
    const CenterlineVec& end = atBack ? line.back() : line.front();
    CenterlineVec d{};
    for (size_t n = 1; n < line.size(); ++n) {
        const CenterlineVec& p = atBack ? line[line.size() - 1 - n] : line[n];
        if (CenterlineGeometry::distance(p, end) >= kEndDirectionMm || n + 1 == line.size()) {
            for (int k = 0; k < 3; ++k)
                d[size_t(k)] =
                    atBack ? end[size_t(k)] - p[size_t(k)] : p[size_t(k)] - end[size_t(k)];
            break;
        }
    }
    return d;
}

/// The free piece ends nearest the chain's end (straight-line distance), nearest first.
std::vector<PieceEnd> nearestEnds(const std::vector<Line>& pieces, const std::vector<bool>& used,
                                  const CenterlineVec& from, size_t count) {
    std::vector<std::pair<double, PieceEnd>> ends;
    for (size_t p = 0; p < pieces.size(); ++p)
        for (bool back : {false, true})
            if (!used[p])
                ends.push_back({CenterlineGeometry::distance(from, back ? pieces[p].back()
                                                                        : pieces[p].front()),
                                {p, back}});
    std::sort(ends.begin(), ends.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<PieceEnd> out;
    for (size_t e = 0; e < ends.size() && e < count; ++e)
        out.push_back(ends[e].second);
    return out;
}

/// Chains the pieces from the rectum end. Each time the few nearest free ends are tried
/// and the cheapest join wins (through tagged fluid or collapsed lumen rather than fat;
/// the nearest end when there is no router, joined straight).
Line chainPieces(std::vector<Line> pieces, PieceEnd start, const JoinRouter* router,
                 std::vector<LumenJoin>& joins) {
    if (start.atBack)
        std::reverse(pieces[start.piece].begin(), pieces[start.piece].end());
    Line chain = pieces[start.piece];
    std::vector<bool> used(pieces.size(), false);
    used[start.piece] = true;
    for (size_t joined = 1; joined < pieces.size(); ++joined) {
        const std::vector<PieceEnd> candidates =
            nearestEnds(pieces, used, chain.back(), router ? kJoinCandidates : 1);
        LumenJoin best;
        PieceEnd next = candidates.front();
        for (const PieceEnd& end : candidates) {
            const Line& piece = pieces[end.piece];
            Line entered = piece;
            if (end.atBack)
                std::reverse(entered.begin(), entered.end());
            LumenJoin join = router ? router->route(chain.back(), direction(chain, true),
                                                    entered.front(), direction(entered, false))
                                    : JoinRouter::straight(chain.back(), entered.front());
            if (best.path.empty() || join.cost < best.cost) {
                best = std::move(join);
                next = end;
            }
        }
        Line& piece = pieces[next.piece];
        if (next.atBack)
            std::reverse(piece.begin(), piece.end());
        chain.insert(chain.end(), best.path.begin() + 1, best.path.end() - 1);
        chain.insert(chain.end(), piece.begin(), piece.end());
        used[next.piece] = true;
        joins.push_back(std::move(best));
    }
    return chain;
}

/// The centred path of one piece, in mm, both ends trimmed to their last touching ball.
/// A piece routed before, identical in cells, distances and waypoints, keeps its route.
Line piecePath(const CenterlineGraph& graph, const CenterlineGeometry& geometry,
               const std::vector<int>& nodes, double cellMm, const Progress& progress,
               const std::vector<int>& waypoints, CenterlineCache* cache) {
    std::vector<int> here;
    for (int w : waypoints)
        if (std::find(nodes.begin(), nodes.end(), w) != nodes.end())
            here.push_back(w);
    std::vector<int> route;
    if (cache)
        route = cache->entries().find(graph, nodes, here);
    if (route.empty()) {
        route = PieceRouter::route(graph, nodes, cellMm, progress, here);
        if (cache)
            cache->entries().keep(graph, nodes, here, route);
    }
    Line line;
    for (int node : route)
        line.push_back(geometry.toMm(graph.fullIndex(node)));
    geometry.trimStart(line);
    std::reverse(line.begin(), line.end());
    geometry.trimStart(line);
    std::reverse(line.begin(), line.end());
    return line;
}

/// Whether a piece's path is shorter than the piece is wide: a round pocket, not colon.
bool isBlob(const Line& path, const CenterlineGeometry& geometry) {
    double widest = 0;
    for (const CenterlineVec& p : path)
        widest = std::max(widest, geometry.distanceAt(p));
    return CenterlineGeometry::length(path) < widest;
}

/// The centred path of every piece large enough to matter (the largest always, the others
/// when they are tube-like); notes the ignored ones.
std::vector<Line> piecePaths(const CenterlineGraph& graph, const CenterlineGeometry& geometry,
                             int factor, double cellMm, const Progress& progress,
                             const std::vector<int>& waypoints, CenterlineCache* cache,
                             std::vector<std::string>& notes) {
    const std::vector<std::vector<int>> components = graph.components(progress);
    progress("centerline", 0.2);
    std::vector<Line> pieces;
    size_t ignoredNodes = 0, ignoredPieces = 0, blobs = 0;
    const size_t minNodes =
        std::max<size_t>(kMinPieceNodes, size_t(kMinPieceFraction * components.front().size()));
    for (const auto& nodes : components) {
        if (nodes.size() < minNodes || pieces.size() == kMaxPieces) {
            ++ignoredPieces;
            ignoredNodes += nodes.size();
            continue;
        }
        Line path = piecePath(graph, geometry, nodes, cellMm, progress, waypoints, cache);
        const bool visited = std::any_of(waypoints.begin(), waypoints.end(), [&](int w) {
            return std::find(nodes.begin(), nodes.end(), w) != nodes.end();
        });
        if (!pieces.empty() && !visited && isBlob(path, geometry)) {
            ++blobs;
        } else {
            pieces.push_back(std::move(path));
        }
        progress("centerline", 0.2 + 0.6 * double(pieces.size()) / double(components.size()));
    }
    if (ignoredPieces)
        notes.push_back("ignored " + std::to_string(ignoredPieces) + " small lumen pieces (" +
                        std::to_string(ignoredNodes * size_t(factor * factor * factor)) +
                        " voxels or fewer)");
    if (blobs)
        notes.push_back("ignored " + std::to_string(blobs) +
                        " round lumen pieces (gas pockets, not tube)");
    return pieces;
}

/// The graph nodes of the waypoints (mm, grid world); notes those outside the lumen.
std::vector<int> waypointNodes(const CenterlineGraph& graph, vtkImageData* lumen,
                               const std::vector<std::array<double, 3>>& waypointsMm,
                               std::vector<std::string>& notes) {
    const double* origin = lumen->GetOrigin();
    const double* spacing = lumen->GetSpacing();
    const int* extent = lumen->GetExtent();
    std::vector<int> nodes;
    for (size_t w = 0; w < waypointsMm.size(); ++w) {
        std::array<double, 3> local{};
        for (int a = 0; a < 3; ++a)
            local[size_t(a)] = waypointsMm[w][size_t(a)] - origin[a] - extent[2 * a] * spacing[a];
        // A click lands near the wall at times: the nearest node within two cells of it.
        int node = graph.nodeAt(local);
        const double cell = graph.cellMm();
        for (int r = 1; r <= 2 && node < 0; ++r)
            for (int d = 0; d < 27 && node < 0; ++d) {
                std::array<double, 3> near = local;
                near[0] += r * cell * (d % 3 - 1);
                near[1] += r * cell * (d / 3 % 3 - 1);
                near[2] += r * cell * (d / 9 - 1);
                node = graph.nodeAt(near);
            }
        if (node < 0) {
            notes.push_back("waypoint " + std::to_string(w + 1) +
                            " is not in the lumen: the path does not pass through it");
            continue;
        }
        nodes.push_back(node);
    }
    if (!nodes.empty())
        notes.push_back("the path passes through " + std::to_string(nodes.size()) +
                        " waypoint(s) set by the reader");
    return nodes;
}

CenterlineJoin publicJoin(const LumenJoin& join, const CenterlineGeometry& geometry) {
    CenterlineJoin out;
    out.lengthMm = join.lengthMm;
    out.fluidMm = join.fluidMm;
    out.tissueMm = join.tissueMm;
    out.fatMm = join.fatMm;
    out.gasMm = join.gasMm;
    out.summary = join.summary();
    for (const CenterlineVec& p : join.path)
        out.ijk.push_back(geometry.toIndex(p));
    return out;
}

/// Smooths, re-centres and resamples the chained path; fills the result's points.
void finishPath(const Line& chain, const CenterlineGeometry& geometry, vtkImageData* lumen,
                double coarseMm, double stepMm, CenterlineResult& result) {
    const double* spacing = lumen->GetSpacing();
    const double minSpacing = std::min({spacing[0], spacing[1], spacing[2]});
    const double fineStep = 0.5 * std::min(stepMm, minSpacing);
    Line line = CenterlineGeometry::resample(chain, fineStep);
    const double sigma = 2.0 * coarseMm; // Gaussian width of the smoothing, mm
    const int iterations = int(std::ceil(2.0 * (sigma / fineStep) * (sigma / fineStep)));
    geometry.smooth(line, iterations);
    geometry.recentre(line, 1.5 * coarseMm);
    geometry.smooth(line, iterations / 4);
    line = CenterlineGeometry::resample(line, stepMm);
    const double* origin = lumen->GetOrigin();
    const int* extent = lumen->GetExtent();
    for (const CenterlineVec& p : line) {
        CenterlinePoint point;
        const std::array<double, 3> local = geometry.toIndex(p);
        for (int a = 0; a < 3; ++a) {
            point.ijk[size_t(a)] = extent[2 * a] + local[size_t(a)];
            point.xyzMm[size_t(a)] = origin[a] + point.ijk[size_t(a)] * spacing[a];
        }
        point.radiusMm = geometry.distanceAt(p);
        result.points.push_back(point);
    }
    result.lengthMm = CenterlineGeometry::length(line);
}

} // namespace

CenterlineResult CenterlineExtractor::extract(vtkImageData* lumen,
                                              const std::vector<float>& distanceMm,
                                              const std::array<double, 9>& axesLps,
                                              const Options& options, const Progress& progress) {
    if (!lumen)
        throw InputError("centerline: no lumen mask");
    if (!(options.stepMm > 0 && std::isfinite(options.stepMm)))
        throw InputError("centerline: the step must be a positive number of mm");
    std::array<int, 3> dims{};
    lumen->GetDimensions(dims.data());
    const size_t count = size_t(dims[0]) * dims[1] * dims[2];
    if (count == 0 || distanceMm.size() != count)
        throw InputError("centerline: the distance field does not match the lumen grid");
    std::vector<uint8_t> copy;
    const uint8_t* mask = maskBytes(lumen, copy, "centerline");
    const long long lumenVoxels = std::count_if(mask, mask + count, [](uint8_t v) { return v; });
    if (lumenVoxels == 0)
        throw NoColonError("no colon lumen: the lumen mask is empty");
    if (lumenVoxels < kMinLumenVoxels)
        throw NoColonError("colon lumen too small for a centerline (" +
                           std::to_string(lumenVoxels) + " voxels)");
    const double* s = lumen->GetSpacing();
    const std::array<double, 3> spacing{s[0], s[1], s[2]};
    progress("centerline", 0.0);

    int factor = searchFactor(lumenVoxels, (long long)count);
    CenterlineGraph graph(mask, distanceMm.data(), dims, spacing, factor);
    if (graph.nodeCount() < kMinPieceNodes) {
        factor = 1;
        graph = CenterlineGraph(mask, distanceMm.data(), dims, spacing, 1);
    }
    const CenterlineGeometry geometry(mask, distanceMm.data(), dims, spacing);
    CenterlineResult result;
    const double cellMm = factor * std::min({spacing[0], spacing[1], spacing[2]});
    const std::vector<int> waypoints =
        waypointNodes(graph, lumen, options.waypointsMm, result.notes);
    if (options.cache)
        options.cache->entries().begin();
    const std::vector<Line> pieces = piecePaths(graph, geometry, factor, cellMm, progress,
                                                waypoints, options.cache, result.notes);
    if (options.cache)
        options.cache->entries().end();
    if (pieces.empty())
        throw NoColonError("colon lumen too fragmented for a centerline: no piece has " +
                           std::to_string(kMinPieceNodes * factor * factor * factor) + " voxels");
    const CenterlineVec centre =
        geometry.toMm({0.5 * (dims[0] - 1), 0.5 * (dims[1] - 1), 0.5 * (dims[2] - 1)});
    std::unique_ptr<JoinRouter> router;
    if (options.ct && options.ct->GetScalarType() == VTK_SHORT &&
        options.ct->GetNumberOfPoints() == vtkIdType(count))
        router = std::make_unique<JoinRouter>(
            static_cast<const std::int16_t*>(options.ct->GetScalarPointer()), mask, dims, spacing);
    CenterlineVec hint{};
    const bool hasHint = options.rectumHint[0] >= 0;
    if (hasHint)
        hint = geometry.toMm({double(options.rectumHint[0]), double(options.rectumHint[1]),
                              double(options.rectumHint[2])});
    std::string endNote;
    std::vector<LumenJoin> joins;
    const Line chain = chainPieces(pieces,
                                   rectumEnd(pieces, axesLps, centre, hasHint ? &hint : nullptr,
                                             options.rectumHintReason, endNote),
                                   router.get(), joins);
    result.notes.push_back(endNote + "; cecum end: the other end of the route");
    result.segments = int(pieces.size());
    if (!joins.empty()) {
        std::string gaps;
        for (size_t j = 0; j < joins.size(); ++j) {
            char buffer[32];
            std::snprintf(
                buffer, sizeof buffer, "%s%.1f", j ? ", " : "",
                CenterlineGeometry::distance(joins[j].path.front(), joins[j].path.back()));
            gaps += buffer;
        }
        result.notes.push_back("joined " + std::to_string(pieces.size()) +
                               " segments across gaps of " + gaps + " mm");
    }
    for (size_t j = 0; j < joins.size(); ++j) {
        result.joins.push_back(publicJoin(joins[j], geometry));
        result.notes.push_back("joined segment " + std::to_string(j + 1) + " to " +
                               std::to_string(j + 2) + " over " + joins[j].summary());
    }
    const double coarseMm = factor * std::min({spacing[0], spacing[1], spacing[2]});
    finishPath(chain, geometry, lumen, coarseMm, options.stepMm, result);
    if (result.points.size() < 2)
        throw NoColonError("colon lumen too small for a centerline (one inscribed ball)");
    std::vector<CenterlineVec> cameras;
    for (const CenterlinePoint& p : result.points)
        cameras.push_back(
            geometry.toMm({p.ijk[0] - lumen->GetExtent()[0], p.ijk[1] - lumen->GetExtent()[2],
                           p.ijk[2] - lumen->GetExtent()[4]}));
    result.lumenCoverage = PathReach::fraction(graph, cameras, PieceRouter::kReachSlackMm);
    progress.check();
    progress("centerline", 1.0);
    return result;
}

} // namespace wvc
