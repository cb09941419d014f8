#pragma once
/// @file CenterlineScore.h
/// @brief Test helper: distances between a computed centerline and a reference path.

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace wvc::test {

using Point = std::array<double, 3>;

/// @brief Distances between two polylines (mm).
class CenterlineScore {
public:
    static double distance(const Point& a, const Point& b) {
        return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                         (a[2] - b[2]) * (a[2] - b[2]));
    }

    /// Distance from p to the nearest point of a polyline.
    static double toPolyline(const Point& p, const std::vector<Point>& line) {
        if (line.size() == 1)
            return distance(p, line[0]);
        double best = 1e300;
        for (size_t i = 1; i < line.size(); ++i)
            best = std::min(best, toSegment(p, line[i - 1], line[i]));
        return best;
    }

    static double length(const std::vector<Point>& line) {
        double total = 0;
        for (size_t i = 1; i < line.size(); ++i)
            total += distance(line[i - 1], line[i]);
        return total;
    }

    /// Mean and max distance from the points of `ours` to the polyline `reference`.
    static std::pair<double, double> meanMax(const std::vector<Point>& ours,
                                             const std::vector<Point>& reference) {
        double mean = 0, max = 0;
        for (const Point& p : ours) {
            const double d = toPolyline(p, reference);
            mean += d / double(ours.size());
            max = std::max(max, d);
        }
        return {mean, max};
    }

    /// For each segment of `reference` (by its midpoint), the distance to `ours`, with the
    /// segment's length: sorted nearest first.
    static std::vector<std::pair<double, double>>
    alongReference(const std::vector<Point>& reference, const std::vector<Point>& ours) {
        std::vector<std::pair<double, double>> out;
        for (size_t i = 1; i < reference.size(); ++i) {
            Point mid;
            for (int a = 0; a < 3; ++a)
                mid[a] = 0.5 * (reference[i - 1][a] + reference[i][a]);
            out.push_back({toPolyline(mid, ours), distance(reference[i - 1], reference[i])});
        }
        std::sort(out.begin(), out.end());
        return out;
    }

    /// Fraction of the reference's length lying within `toleranceMm` of `ours`.
    static double coverage(const std::vector<Point>& reference, const std::vector<Point>& ours,
                           double toleranceMm) {
        double covered = 0, total = 0;
        for (const auto& [d, len] : alongReference(reference, ours)) {
            total += len;
            covered += d <= toleranceMm ? len : 0.0;
        }
        return total > 0 ? covered / total : 0.0;
    }

    /// Mean distance to `ours` over the best `fraction` of the reference's length.
    static double bestFractionMean(const std::vector<Point>& reference,
                                   const std::vector<Point>& ours, double fraction) {
        const auto along = alongReference(reference, ours);
        double total = 0;
        for (const auto& e : along)
            total += e.second;
        double used = 0, sum = 0;
        for (const auto& [d, len] : along) {
            if (used >= fraction * total)
                break;
            const double take = std::min(len, fraction * total - used);
            sum += d * take;
            used += take;
        }
        return used > 0 ? sum / used : 0.0;
    }

private:
    static double toSegment(const Point& p, const Point& a, const Point& b) {
        Point ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const double len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
        double t = 0;
        if (len2 > 0)
            t = ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1] + (p[2] - a[2]) * ab[2]) / len2;
        t = std::clamp(t, 0.0, 1.0);
        return distance(p, {a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]});
    }
};

} // namespace wvc::test
