/// @file PathContacts.cxx
/// @brief Smooth displacement fields along the path that close or keep open the gaps where
/// the tube meets itself.

#include "PathContacts.h"

#include <algorithm>
#include <cmath>

namespace wvc {

namespace {

constexpr double kTaperMm = 25.0;
constexpr double kSmoothMm = 6.0; ///< Gaussian width of the displacement smoothing
constexpr int kCoarse = 4;        ///< samples per comparison step (2 mm at 0.5 mm)
constexpr double kWallReachMm = 3.0;

double clampedSmoothstep(double u) {
    u = std::clamp(u, 0.0, 1.0);
    return u * u * (3.0 - 2.0 * u);
}

/// 1 inside [begin, end], falling to 0 over kTaperMm outside.
double plateau(double s, double begin, double end) {
    if (s < begin)
        return clampedSmoothstep(1.0 - (begin - s) / kTaperMm);
    if (s > end)
        return clampedSmoothstep(1.0 - (s - end) / kTaperMm);
    return 1.0;
}

/// Gaussian smoothing of a displacement field along the samples.
std::vector<Vec3> smoothAlong(const std::vector<Vec3>& d, double stepMm) {
    const int radius = int(std::ceil(3 * kSmoothMm / stepMm));
    std::vector<double> w(radius + 1);
    for (int k = 0; k <= radius; ++k)
        w[k] = std::exp(-0.5 * std::pow(k * stepMm / kSmoothMm, 2));
    const int n = int(d.size());
    std::vector<Vec3> out(d.size());
    for (int i = 0; i < n; ++i) {
        Vec3 acc;
        double total = 0;
        for (int k = -radius; k <= radius; ++k) {
            const int j = i + k;
            if (j < 0 || j >= n)
                continue;
            acc = acc + d[j] * w[std::abs(k)];
            total += w[std::abs(k)];
        }
        out[i] = acc * (1.0 / total);
    }
    return out;
}

ColonPath displaced(const ColonPath& path, const std::vector<Vec3>& d) {
    std::vector<PathSample> samples = path.samples();
    for (std::size_t i = 0; i < samples.size(); ++i)
        samples[i].p = samples[i].p + d[i];
    return ColonPath::fromSamples(samples, path.stepMm());
}

/// Index of the sample of [begin, end) nearest to p.
int nearestIn(const std::vector<PathSample>& s, int begin, int end, const Vec3& p) {
    int best = begin;
    double bestD = 1e30;
    for (int j = begin; j < end; ++j) {
        const double d = (s[j].p - p).norm();
        if (d < bestD)
            bestD = d, best = j;
    }
    return best;
}

/// One pulling pass: each sample of the shorter stretch and its nearest sample of the other
/// move symmetrically to a surface gap of septumMm, weighted by their plateaus.
std::vector<Vec3> pullPass(const ColonPath& path, double aBegin, double aEnd, double bBegin,
                           double bEnd, double press) {
    const auto& s = path.samples();
    std::vector<Vec3> d(s.size());
    std::vector<double> weight(s.size(), 0.0);
    const int b0 = std::max(0, path.indexAt(bBegin - kTaperMm));
    const int b1 = std::min(int(s.size()), path.indexAt(bEnd + kTaperMm) + 1);
    for (int i = path.indexAt(aBegin - kTaperMm); i <= path.indexAt(aEnd + kTaperMm); ++i) {
        const int j = nearestIn(s, b0, b1, s[i].p);
        const Vec3 across = s[i].p - s[j].p;
        const double distance = std::max(across.norm(), 1e-6);
        const double want = (s[i].radiusMm + s[j].radiusMm) * (1 - press);
        const double w = std::min(plateau(s[i].s, aBegin, aEnd), plateau(s[j].s, bBegin, bEnd));
        const Vec3 move = across * (0.5 * (want - distance) / distance * w);
        d[i] = d[i] + move;
        d[j] = d[j] - move;
        weight[i] += 1, weight[j] += 1;
    }
    for (std::size_t i = 0; i < d.size(); ++i)
        if (weight[i] > 0)
            d[i] = d[i] * (1.0 / weight[i]);
    return d;
}

} // namespace

bool PathContacts::farAlong(const PathSample& a, const PathSample& b) {
    const double reach = a.radiusMm + b.radiusMm + 2 * kWallReachMm;
    return std::fabs(a.s - b.s) > 1.6 * reach;
}

ColonPath PathContacts::bringTogether(const ColonPath& path, double aBegin, double aEnd,
                                      double bBegin, double bEnd, double press) {
    ColonPath out = path;
    for (int pass = 0; pass < 12; ++pass)
        out = displaced(
            out, smoothAlong(pullPass(out, aBegin, aEnd, bBegin, bEnd, press), out.stepMm()));
    return out;
}

ColonPath PathContacts::keepApart(const ColonPath& path, double press) {
    ColonPath out = path;
    for (int pass = 0; pass < 20; ++pass) {
        const auto& s = out.samples();
        std::vector<Vec3> d(s.size());
        bool overlap = false;
        for (std::size_t i = 0; i < s.size(); i += kCoarse)
            for (std::size_t j = i + kCoarse; j < s.size(); j += kCoarse) {
                if (!farAlong(s[i], s[j]))
                    continue;
                const Vec3 across = s[i].p - s[j].p;
                const double distance = std::max(across.norm(), 1e-6);
                const double want = (s[i].radiusMm + s[j].radiusMm) * (1 - press);
                if (distance >= want - 0.05)
                    continue;
                overlap = true;
                const Vec3 move = across * (0.5 * (want - distance) / distance);
                for (std::size_t k = i; k < std::min(i + kCoarse, s.size()); ++k)
                    d[k] = d[k] + move;
                for (std::size_t k = j; k < std::min(j + kCoarse, s.size()); ++k)
                    d[k] = d[k] - move;
            }
        if (!overlap)
            break;
        out = displaced(out, smoothAlong(d, out.stepMm()));
    }
    return out;
}

std::vector<PathContact> PathContacts::contacts(const ColonPath& path) {
    const auto& s = path.samples();
    std::vector<PathContact> found;
    PathContact open;
    bool inContact = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
        double nearestGap = 1e30;
        std::size_t partner = 0;
        for (std::size_t j = i + 1; j < s.size(); ++j) {
            if (!farAlong(s[i], s[j]))
                continue;
            const double gap = (s[i].p - s[j].p).norm() - s[i].radiusMm - s[j].radiusMm;
            if (gap < nearestGap)
                nearestGap = gap, partner = j;
        }
        const bool touching = nearestGap <= 0.0;
        if (touching && !inContact) {
            open = {s[i].s, s[i].s, s[partner].s, s[partner].s, 0};
            inContact = true;
        }
        if (touching) {
            open.firstEndS = s[i].s;
            open.secondBeginS = std::min(open.secondBeginS, s[partner].s);
            open.secondEndS = std::max(open.secondEndS, s[partner].s);
        }
        if (inContact && (!touching || i + 1 == s.size())) {
            open.lengthMm = open.firstEndS - open.firstBeginS;
            if (open.lengthMm > 2.0)
                found.push_back(open);
            inContact = false;
        }
    }
    return found;
}

} // namespace wvc
