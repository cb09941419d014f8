/// @file CenterlineGeometry.cxx
/// @brief Polyline resampling, smoothing, re-centring and end trimming on the distance field.

#include "CenterlineGeometry.h"

#include <algorithm>
#include <cmath>

namespace wvc {
namespace {

CenterlineVec add(const CenterlineVec& a, const CenterlineVec& b, double scale = 1.0) {
    return {a[0] + scale * b[0], a[1] + scale * b[1], a[2] + scale * b[2]};
}
CenterlineVec sub(const CenterlineVec& a, const CenterlineVec& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot(const CenterlineVec& a, const CenterlineVec& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

} // namespace

CenterlineGeometry::CenterlineGeometry(const uint8_t* mask, const float* distanceMm,
                                       const std::array<int, 3>& dims,
                                       const std::array<double, 3>& spacing)
    : mask_(mask), distanceMm_(distanceMm), dims_(dims), spacing_(spacing) {}

CenterlineVec CenterlineGeometry::toMm(const std::array<double, 3>& index) const {
    return {index[0] * spacing_[0], index[1] * spacing_[1], index[2] * spacing_[2]};
}

std::array<double, 3> CenterlineGeometry::toIndex(const CenterlineVec& p) const {
    return {p[0] / spacing_[0], p[1] / spacing_[1], p[2] / spacing_[2]};
}

double CenterlineGeometry::distanceAt(const CenterlineVec& p) const {
    const std::array<double, 3> x = toIndex(p);
    int base[3];
    double frac[3];
    for (int a = 0; a < 3; ++a) {
        if (!(x[a] >= -0.5 && x[a] <= dims_[a] - 0.5))
            return 0.0;
        const double c = std::clamp(x[a], 0.0, double(dims_[a] - 1));
        base[a] = std::min(int(c), std::max(dims_[a] - 2, 0));
        frac[a] = dims_[a] > 1 ? c - base[a] : 0.0;
    }
    double sum = 0;
    for (int corner = 0; corner < 8; ++corner) {
        double weight = 1;
        size_t index = 0;
        size_t stride = 1;
        for (int a = 0; a < 3; ++a) {
            const int up = (corner >> a) & 1;
            weight *= up ? frac[a] : 1.0 - frac[a];
            const int at = std::min(base[a] + up, dims_[a] - 1);
            index += size_t(at) * stride;
            stride *= size_t(dims_[a]);
        }
        if (weight > 0)
            sum += weight * distanceMm_[index];
    }
    return sum;
}

bool CenterlineGeometry::insideLumen(const CenterlineVec& p) const {
    const std::array<double, 3> x = toIndex(p);
    size_t index = 0;
    size_t stride = 1;
    for (int a = 0; a < 3; ++a) {
        const long at = std::lround(x[a]);
        if (at < 0 || at >= dims_[a])
            return false;
        index += size_t(at) * stride;
        stride *= size_t(dims_[a]);
    }
    return mask_[index] != 0;
}

double CenterlineGeometry::distance(const CenterlineVec& a, const CenterlineVec& b) {
    const CenterlineVec d = sub(a, b);
    return std::sqrt(dot(d, d));
}

double CenterlineGeometry::length(const std::vector<CenterlineVec>& line) {
    double total = 0;
    for (size_t i = 1; i < line.size(); ++i)
        total += distance(line[i - 1], line[i]);
    return total;
}

std::vector<CenterlineVec> CenterlineGeometry::resample(const std::vector<CenterlineVec>& line,
                                                        double step) {
    if (line.size() < 2)
        return line;
    std::vector<CenterlineVec> out{line.front()};
    double carried = 0; // arc length since the last emitted point
    for (size_t i = 1; i < line.size(); ++i) {
        const double segment = distance(line[i - 1], line[i]);
        double at = step - carried; // position along this segment of the next point
        while (at <= segment) {
            out.push_back(add(line[i - 1], sub(line[i], line[i - 1]), at / segment));
            at += step;
        }
        carried = segment - (at - step);
    }
    if (carried > 1e-6 * step)
        out.push_back(line.back());
    else
        out.back() = line.back();
    return out;
}

void CenterlineGeometry::smooth(std::vector<CenterlineVec>& line, int iterations) const {
    if (line.size() < 3)
        return;
    std::vector<CenterlineVec> next = line;
    for (int it = 0; it < iterations; ++it) {
        for (size_t i = 1; i + 1 < line.size(); ++i) {
            CenterlineVec p;
            for (int a = 0; a < 3; ++a)
                p[a] = 0.5 * line[i][a] + 0.25 * (line[i - 1][a] + line[i + 1][a]);
            next[i] = (!insideLumen(p) && insideLumen(line[i])) ? line[i] : p;
        }
        line.swap(next);
        next.front() = line.front();
        next.back() = line.back();
    }
}

CenterlineVec CenterlineGeometry::gradientAt(const CenterlineVec& p) const {
    CenterlineVec g{};
    for (int a = 0; a < 3; ++a) {
        CenterlineVec lo = p, hi = p;
        const double h = 0.5 * spacing_[a];
        lo[a] -= h;
        hi[a] += h;
        g[a] = (distanceAt(hi) - distanceAt(lo)) / (2 * h);
    }
    return g;
}

void CenterlineGeometry::recentre(std::vector<CenterlineVec>& line, double maxShiftMm) const {
    if (line.size() < 2)
        return;
    const double minSpacing = std::min({spacing_[0], spacing_[1], spacing_[2]});
    const std::vector<CenterlineVec> original = line;
    for (size_t i = 0; i < line.size(); ++i) {
        CenterlineVec t = sub(original[std::min(i + 1, line.size() - 1)], original[i ? i - 1 : 0]);
        const double tn = std::sqrt(dot(t, t));
        if (tn <= 0 || !insideLumen(line[i]))
            continue;
        t = add({0, 0, 0}, t, 1.0 / tn);
        CenterlineVec p = line[i];
        double here = distanceAt(p);
        double stepMm = 0.5 * minSpacing;
        for (int iteration = 0; iteration < 24 && stepMm > 0.05 * minSpacing; ++iteration) {
            CenterlineVec g = gradientAt(p);
            g = add(g, t, -dot(g, t));
            const double gn = std::sqrt(dot(g, g));
            if (gn < 1e-6)
                break;
            const CenterlineVec candidate = add(p, g, stepMm / gn);
            const double there = distanceAt(candidate);
            if (there > here && distance(candidate, line[i]) <= maxShiftMm) {
                p = candidate;
                here = there;
            } else {
                stepMm *= 0.5;
            }
        }
        line[i] = p;
    }
}

void CenterlineGeometry::trimStart(std::vector<CenterlineVec>& line) const {
    if (line.size() < 2)
        return;
    // Candidates: the leading points whose inscribed ball reaches the path's first point
    // (within a voxel: distances run between voxel centres). The new start is the first of
    // them that is as central as the most central one, i.e. the centre of the end's ball.
    const double voxel = std::min({spacing_[0], spacing_[1], spacing_[2]});
    const CenterlineVec end = line.front();
    size_t candidates = 1;
    double deepest = distanceAt(end);
    while (candidates < line.size()) {
        const double d = distanceAt(line[candidates]);
        if (distance(line[candidates], end) > d + voxel)
            break;
        deepest = std::max(deepest, d);
        ++candidates;
    }
    size_t start = 0;
    while (distanceAt(line[start]) < deepest - 0.5 * voxel)
        ++start;
    if (candidates == line.size() && start + 1 == line.size())
        return; // the whole piece is one ball: keep it as it is
    line.erase(line.begin(), line.begin() + long(start));
}

} // namespace wvc
