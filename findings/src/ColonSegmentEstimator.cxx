#include "wvc/findings/ColonSegmentEstimator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wvc {

namespace {
constexpr double kRectumFraction = 0.07;
constexpr double kCecumFraction = 0.06;
/// Fallback boundaries (fractions of the length) of sigmoid .. cecum.
constexpr double kFallback[kColonSegmentCount] = {0.0, 0.07, 0.30, 0.45, 0.75, 0.94};

double distance2(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return dx * dx + dy * dy + dz * dz;
}

/// The first index whose arc length reaches `s`.
int indexAt(const std::vector<double>& arc, double s) {
    const auto it = std::lower_bound(arc.begin(), arc.end(), s);
    return static_cast<int>(std::min<std::ptrdiff_t>(it - arc.begin(), arc.size() - 1));
}
} // namespace

ColonSegmentEstimator::ColonSegmentEstimator(std::vector<std::array<double, 3>> pathMm,
                                             const std::array<double, 9>& axesLps)
    : path_(std::move(pathMm)), axes_(axesLps) {
    std::vector<double> arc(path_.size(), 0.0);
    for (std::size_t i = 1; i < path_.size(); ++i)
        arc[i] = arc[i - 1] + std::sqrt(distance2(path_[i], path_[i - 1]));
    const double total = arc.empty() ? 0.0 : arc.back();
    if (path_.size() < 8 || !(total > 0.0)) {
        first_.fill(0);
        return;
    }
    byLandmarks(arc, total);
}

void ColonSegmentEstimator::byFractions(const std::vector<double>& arc, double total) {
    for (int s = 0; s < kColonSegmentCount; ++s)
        first_[s] = indexAt(arc, kFallback[s] * total);
}

void ColonSegmentEstimator::byLandmarks(const std::vector<double>& arc, double total) {
    // World (grid) offsets -> patient left and superior: LPS column c of the axes matrix.
    const auto lps = [this](const std::array<double, 3>& p, int c) {
        return axes_[c] * p[0] + axes_[3 + c] * p[1] + axes_[6 + c] * p[2];
    };
    const int n = static_cast<int>(path_.size());
    const int lo = indexAt(arc, 0.2 * total), mid = indexAt(arc, 0.75 * total);
    int splenic = -1, hepatic = -1;
    double best = -std::numeric_limits<double>::max();
    for (int i = lo; i <= mid; ++i) {
        const double v = lps(path_[i], 2) + lps(path_[i], 0);
        if (v > best)
            best = v, splenic = i;
    }
    const int hi = indexAt(arc, 0.95 * total);
    best = -std::numeric_limits<double>::max();
    for (int i = std::max(splenic + 1, indexAt(arc, 0.5 * total)); i <= hi; ++i) {
        const double v = lps(path_[i], 2) - lps(path_[i], 0);
        if (v > best)
            best = v, hepatic = i;
    }
    const int rectumEnd = indexAt(arc, kRectumFraction * total);
    const int cecumStart = indexAt(arc, (1.0 - kCecumFraction) * total);
    int descending = splenic;
    while (descending > rectumEnd + 1 && lps(path_[descending - 1], 2) <= lps(path_[descending], 2))
        --descending;
    if (splenic < 0 || hepatic < 0 ||
        !(rectumEnd < descending && descending < splenic && splenic < hepatic &&
          hepatic < cecumStart && cecumStart < n)) {
        byFractions(arc, total);
        return;
    }
    first_ = {0, rectumEnd, descending, splenic, hepatic, cecumStart};
}

ColonSegment ColonSegmentEstimator::segmentAt(int index) const {
    if (path_.empty())
        return ColonSegment::Rectum;
    index = std::clamp(index, 0, static_cast<int>(path_.size()) - 1);
    int segment = 0;
    for (int s = 1; s < kColonSegmentCount; ++s)
        if (index >= first_[s] && first_[s] > 0)
            segment = s;
    return static_cast<ColonSegment>(segment);
}

int ColonSegmentEstimator::nearestIndex(const std::array<double, 3>& pointMm) const {
    int bestIndex = 0;
    double best = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < path_.size(); ++i) {
        const double d = distance2(path_[i], pointMm);
        if (d < best)
            best = d, bestIndex = static_cast<int>(i);
    }
    return bestIndex;
}

ColonSegment ColonSegmentEstimator::segmentOf(const std::array<double, 3>& pointMm) const {
    return segmentAt(nearestIndex(pointMm));
}

} // namespace wvc
