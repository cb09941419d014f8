/// @file PhantomScore.cxx
/// @brief Brute-force polyline distances (a few thousand points each) and mask overlaps.

#include "wvc/phantom/PhantomScore.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace wvc {

namespace {

constexpr double kCoverageToleranceMm = 5.0;
constexpr double kRectumReachMm = 25.0; ///< a start this close to the true rectum end counts

double toSegment(const ScorePoint& p, const ScorePoint& a, const ScorePoint& b) {
    const ScorePoint ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    double t = 0;
    if (len2 > 0)
        t = ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1] + (p[2] - a[2]) * ab[2]) / len2;
    t = std::clamp(t, 0.0, 1.0);
    return PhantomScore::distance(p, {a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]});
}

/// The voxel of `image` nearest to p (mm), or -1 outside the grid.
long long voxelAt(vtkImageData* image, const ScorePoint& p) {
    double origin[3], spacing[3];
    int dims[3];
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    image->GetDimensions(dims);
    long long index = 0, stride = 1;
    for (int a = 0; a < 3; ++a) {
        const long long i = std::llround((p[a] - origin[a]) / spacing[a]);
        if (i < 0 || i >= dims[a])
            return -1;
        index += i * stride;
        stride *= dims[a];
    }
    return index;
}

/// Index of the sample of `line` nearest to p.
std::size_t nearestIndex(const std::vector<ScorePoint>& line, const ScorePoint& p) {
    std::size_t best = 0;
    double bestD = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < line.size(); ++i) {
        const double d = PhantomScore::distance(p, line[i]);
        if (d < bestD)
            bestD = d, best = i;
    }
    return best;
}

/// Our lumen voxels carrying each distractor label.
void countDistractors(const PhantomTruth& truth, vtkImageData* lumen, PhantomScoreCard& card) {
    if (!truth.distractors || !lumen)
        return;
    const auto* labels = static_cast<const std::uint8_t*>(truth.distractors->GetScalarPointer());
    const auto* mask = static_cast<const std::uint8_t*>(lumen->GetScalarPointer());
    const long long n = truth.distractors->GetNumberOfPoints();
    for (long long v = 0; v < n; ++v) {
        if (!mask[v])
            continue;
        switch (static_cast<PhantomDistractor>(labels[v])) {
        case PhantomDistractor::Stomach:
            ++card.stomachVoxels;
            break;
        case PhantomDistractor::SmallBowelContrast:
            ++card.contrastVoxels;
            break;
        case PhantomDistractor::RectalTube:
            ++card.catheterVoxels;
            break;
        case PhantomDistractor::Table:
            ++card.tableVoxels;
            break;
        default:
            break;
        }
    }
}

} // namespace

double PhantomScore::distance(const ScorePoint& a, const ScorePoint& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
}

double PhantomScore::toPolyline(const ScorePoint& p, const std::vector<ScorePoint>& line) {
    if (line.empty())
        return std::numeric_limits<double>::infinity();
    if (line.size() == 1)
        return distance(p, line[0]);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < line.size(); ++i)
        best = std::min(best, toSegment(p, line[i - 1], line[i]));
    return best;
}

double PhantomScore::coverage(const std::vector<ScorePoint>& reference,
                              const std::vector<ScorePoint>& ours, double toleranceMm) {
    double covered = 0, total = 0;
    for (std::size_t i = 1; i < reference.size(); ++i) {
        const ScorePoint& a = reference[i - 1];
        const ScorePoint& b = reference[i];
        const ScorePoint mid{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
        const double length = distance(a, b);
        total += length;
        covered += toPolyline(mid, ours) <= toleranceMm ? length : 0.0;
    }
    return total > 0 ? covered / total : 0.0;
}

double PhantomScore::meanDistance(const std::vector<ScorePoint>& ours,
                                  const std::vector<ScorePoint>& reference) {
    double sum = 0;
    for (const ScorePoint& p : ours)
        sum += toPolyline(p, reference);
    return ours.empty() ? 0.0 : sum / double(ours.size());
}

double PhantomScore::dice(vtkImageData* a, vtkImageData* b) {
    const auto* ma = static_cast<const std::uint8_t*>(a->GetScalarPointer());
    const auto* mb = static_cast<const std::uint8_t*>(b->GetScalarPointer());
    const long long n = std::min(a->GetNumberOfPoints(), b->GetNumberOfPoints());
    long long both = 0, sa = 0, sb = 0;
    for (long long v = 0; v < n; ++v) {
        sa += ma[v] != 0;
        sb += mb[v] != 0;
        both += ma[v] != 0 && mb[v] != 0;
    }
    return sa + sb > 0 ? 2.0 * double(both) / double(sa + sb) : 1.0;
}

double PhantomScore::lengthOutside(const std::vector<ScorePoint>& path, vtkImageData* lumen,
                                   const PhantomTruth& truth,
                                   const std::vector<PhantomPathRange>& excluded,
                                   double excludeMm) {
    const auto* mask = static_cast<const std::uint8_t*>(lumen->GetScalarPointer());
    const double step = truth.centerlineMm.size() > 1
                            ? distance(truth.centerlineMm[0], truth.centerlineMm[1])
                            : 1.0;
    const auto isExcluded = [&](const ScorePoint& p) {
        if (excluded.empty() || truth.centerlineMm.empty())
            return false;
        const double at = double(nearestIndex(truth.centerlineMm, p));
        for (const PhantomPathRange& r : excluded)
            if (at >= r.firstIndex - excludeMm / step && at <= r.lastIndex + excludeMm / step)
                return true;
        return false;
    };
    double outside = 0;
    for (std::size_t i = 1; i < path.size(); ++i) {
        const long long v = voxelAt(lumen, path[i]);
        if ((v < 0 || !mask[v]) && !isExcluded(path[i]))
            outside += distance(path[i - 1], path[i]);
    }
    return outside;
}

PhantomScoreCard PhantomScore::score(const PhantomTruth& truth, const std::vector<ScorePoint>& path,
                                     vtkImageData* lumen) {
    PhantomScoreCard card;
    const std::vector<ScorePoint>& truePath = truth.centerlineMm;
    if (!truePath.empty() && !path.empty()) {
        card.pathCoverage = coverage(truePath, path, kCoverageToleranceMm);
        card.meanDistanceMm = meanDistance(path, truePath);
        card.startToRectumMm = distance(path.front(), truePath.front());
        card.startToCecumMm = distance(path.front(), truePath.back());
        card.rectumFirst =
            card.startToRectumMm <= kRectumReachMm && card.startToRectumMm < card.startToCecumMm;
    }
    if (lumen && truth.trueLumen) {
        card.lumenDice = dice(truth.trueLumen, lumen);
        // The collapsed stretches and the tapers into them (12 mm) have no true lumen.
        card.outsideLumenMm =
            lengthOutside(path, truth.trueLumen, truth, truth.collapsedRanges, 12.0);
    }
    countDistractors(truth, lumen, card);
    return card;
}

} // namespace wvc
