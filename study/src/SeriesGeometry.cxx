#include "SeriesGeometry.h"

#include "wvc/core/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wvc {
namespace {

constexpr double kDuplicateGapMm = 1e-3;
constexpr double kEvenTolerance = 0.02;    ///< gaps within 2 % of the median are "even"
constexpr double kRegularTolerance = 0.10; ///< gaps within 10 % count as regular
constexpr double kRegularFraction = 0.75;  ///< a series this regular has no odd gaps
constexpr double kGapInRegularSeries = 1.5;
constexpr double kGapInAnySeries = 3.0;
constexpr double kTiltShiftPixels = 0.1;
constexpr double kMaxTiltDegrees = 45.0;
constexpr double kPi = 3.14159265358979323846;

double dot(const Vec3& a, const Vec3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 minus(const Vec3& a, const Vec3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

std::string mm(double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.1f", v);
    return buffer;
}

} // namespace

SeriesGeometry::SeriesGeometry(const SliceStack& stack) {
    if (stack.positions.size() < 2)
        throw InputError("the series has fewer than two slices");
    computeOffsets(stack);
    computeSpacing(stack);
    refuseGaps(stack);
    computeTilt(stack);
}

void SeriesGeometry::computeOffsets(const SliceStack& stack) {
    const Vec3& r = stack.rowDirection;
    const Vec3& c = stack.columnDirection;
    if (std::abs(dot(r, r) - 1.0) > 1e-2 || std::abs(dot(c, c) - 1.0) > 1e-2 ||
        std::abs(dot(r, c)) > 1e-3)
        throw InputError("the series has an invalid image orientation (row and column "
                         "directions are not orthogonal unit vectors)");
    normal_ = cross(r, c);
    const double length = std::sqrt(dot(normal_, normal_));
    for (double& v : normal_)
        v /= length;
    const Vec3& p0 = stack.positions.front();
    offsets_.clear();
    for (const Vec3& p : stack.positions)
        offsets_.push_back(dot(minus(p, p0), normal_));
    for (size_t k = 1; k < offsets_.size(); ++k)
        if (offsets_[k] - offsets_[k - 1] < kDuplicateGapMm)
            throw InputError("the series holds two slices at the same position (z=" +
                             mm(dot(stack.positions[k], normal_)) +
                             " mm); repeated or unsorted acquisitions are not supported");
}

void SeriesGeometry::computeSpacing(const SliceStack&) {
    std::vector<double> gaps;
    for (size_t k = 1; k < offsets_.size(); ++k)
        gaps.push_back(offsets_[k] - offsets_[k - 1]);
    std::vector<double> sorted = gaps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    medianSpacing_ = sorted[sorted.size() / 2];
    minSpacing_ = *std::min_element(gaps.begin(), gaps.end());
    maxSpacing_ = *std::max_element(gaps.begin(), gaps.end());
    evenlySpaced_ = std::all_of(gaps.begin(), gaps.end(), [&](double g) {
        return std::abs(g - medianSpacing_) <= kEvenTolerance * medianSpacing_;
    });
}

void SeriesGeometry::refuseGaps(const SliceStack& stack) const {
    const size_t gapCount = offsets_.size() - 1;
    size_t regular = 0;
    for (size_t k = 1; k < offsets_.size(); ++k)
        if (std::abs(offsets_[k] - offsets_[k - 1] - medianSpacing_) <=
            kRegularTolerance * medianSpacing_)
            ++regular;
    const bool regularSeries = double(regular) >= kRegularFraction * double(gapCount);
    for (size_t k = 1; k < offsets_.size(); ++k) {
        const double gap = offsets_[k] - offsets_[k - 1];
        const bool missing = (regularSeries && gap > kGapInRegularSeries * medianSpacing_) ||
                             gap > kGapInAnySeries * medianSpacing_;
        if (missing)
            throw InputError("the series has missing slices between z=" +
                             mm(dot(stack.positions[k - 1], normal_)) + " and z=" +
                             mm(dot(stack.positions[k], normal_)) + " mm (a gap of " + mm(gap) +
                             " mm where the slices are " + mm(medianSpacing_) + " mm apart)");
    }
}

void SeriesGeometry::computeTilt(const SliceStack& stack) {
    const Vec3& p0 = stack.positions.front();
    shifts_.clear();
    double largest = 0.0;
    for (const Vec3& p : stack.positions) {
        const Vec3 d = minus(p, p0);
        shifts_.push_back({dot(d, stack.rowDirection), dot(d, stack.columnDirection)});
        largest = std::max(largest, std::hypot(shifts_.back()[0], shifts_.back()[1]));
    }
    const double pixel = std::min(stack.pixelSpacingI, stack.pixelSpacingJ);
    tilted_ = largest > kTiltShiftPixels * pixel;
    if (!tilted_)
        return;
    const auto& last = shifts_.back();
    tiltDegrees_ = std::atan2(std::hypot(last[0], last[1]), offsets_.back()) * 180.0 / kPi;
    if (tiltDegrees_ > kMaxTiltDegrees)
        throw InputError("the slices of the series are shifted sideways by more than their "
                         "spacing (a tilt of " +
                         mm(tiltDegrees_) + " degrees); this is not a usable CT stack");
}

} // namespace wvc
