/// @file CenterlineExtractor.cxx
/// @brief Rectum-to-cecum centerline: per-piece minimal centred paths, chained, smoothed.

#include "wvc/study/CenterlineExtractor.h"

#include "MaskBytes.h"

#include "CenterlineGeometry.h"
#include "CenterlineGraph.h"

#include "wvc/core/Error.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace wvc {
namespace {

constexpr long long kMinLumenVoxels = 100;        ///< fewer: "too small"
constexpr long long kMaxSearchNodes = 750'000;    ///< lumen nodes the path search may use
constexpr long long kMaxSearchCells = 24'000'000; ///< grid cells the search graph may index
constexpr double kMinPieceFraction = 0.002;       ///< of the largest piece, else ignored
constexpr int kMinPieceNodes = 8;
constexpr size_t kMaxPieces = 32;     ///< a colon is never in more pieces; the rest is noise
constexpr double kRectumTieMm = 15.0; ///< ends this close in height are a tie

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

/// The rectum end among every piece end: the most inferior, near ties broken towards the
/// posterior midline.
PieceEnd rectumEnd(const std::vector<Line>& pieces, const std::array<double, 9>& axes,
                   const CenterlineVec& volumeCentre) {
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

/// Chains the pieces from the rectum end, each time to the nearest free end.
Line chainPieces(std::vector<Line> pieces, PieceEnd start, std::vector<double>& gapsMm) {
    if (start.atBack)
        std::reverse(pieces[start.piece].begin(), pieces[start.piece].end());
    Line chain = pieces[start.piece];
    std::vector<bool> used(pieces.size(), false);
    used[start.piece] = true;
    for (size_t joined = 1; joined < pieces.size(); ++joined) {
        double nearest = std::numeric_limits<double>::infinity();
        PieceEnd next{};
        for (size_t p = 0; p < pieces.size(); ++p) {
            if (used[p])
                continue;
            for (bool back : {false, true}) {
                const double d = CenterlineGeometry::distance(
                    chain.back(), back ? pieces[p].back() : pieces[p].front());
                if (d < nearest) {
                    nearest = d;
                    next = {p, back};
                }
            }
        }
        Line& piece = pieces[next.piece];
        if (next.atBack)
            std::reverse(piece.begin(), piece.end());
        chain.insert(chain.end(), piece.begin(), piece.end());
        used[next.piece] = true;
        gapsMm.push_back(nearest);
    }
    return chain;
}

/// The centred path of one piece, in mm, both ends trimmed to their last touching ball.
Line piecePath(const CenterlineGraph& graph, const CenterlineGeometry& geometry,
               const std::vector<int>& nodes, const Progress& progress) {
    const int first = graph.farthestEnd(nodes.front(), progress);
    const int second = graph.farthestEnd(first, progress);
    Line line;
    for (int node : graph.minimalPath(first, second, progress))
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
                             int factor, const Progress& progress,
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
        Line path = piecePath(graph, geometry, nodes, progress);
        if (!pieces.empty() && isBlob(path, geometry)) {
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

std::string formatGaps(const std::vector<double>& gaps) {
    std::string text;
    for (size_t g = 0; g < gaps.size(); ++g) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%s%.1f", g ? ", " : "", gaps[g]);
        text += buffer;
    }
    return text + " mm";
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
    const std::vector<Line> pieces = piecePaths(graph, geometry, factor, progress, result.notes);
    if (pieces.empty())
        throw NoColonError("colon lumen too fragmented for a centerline: no piece has " +
                           std::to_string(kMinPieceNodes * factor * factor * factor) + " voxels");
    const CenterlineVec centre =
        geometry.toMm({0.5 * (dims[0] - 1), 0.5 * (dims[1] - 1), 0.5 * (dims[2] - 1)});
    std::vector<double> gaps;
    const Line chain = chainPieces(pieces, rectumEnd(pieces, axesLps, centre), gaps);
    result.segments = int(pieces.size());
    if (!gaps.empty())
        result.notes.push_back("joined " + std::to_string(pieces.size()) +
                               " segments across gaps of " + formatGaps(gaps));
    const double coarseMm = factor * std::min({spacing[0], spacing[1], spacing[2]});
    finishPath(chain, geometry, lumen, coarseMm, options.stepMm, result);
    if (result.points.size() < 2)
        throw NoColonError("colon lumen too small for a centerline (one inscribed ball)");
    progress.check();
    progress("centerline", 1.0);
    return result;
}

} // namespace wvc
