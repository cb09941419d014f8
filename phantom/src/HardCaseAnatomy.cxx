/// @file HardCaseAnatomy.cxx
/// @brief The colon of a hard-case phantom: a tangled sigmoid, touching loops, a collapsed
/// and a submerged segment, and the path-related facts the ground truth reports.

#include "ColonAnatomy.h"

#include "BodyModel.h"
#include "HardCaseDistractors.h"
#include "PhantomRandom.h"

#include <algorithm>
#include <cmath>

namespace wvc {

namespace {

constexpr double kHardCasePathStepMm = 0.5;
constexpr double kCollapsedMm = 40.0;   ///< length without lumen
constexpr double kCollapseTaperMm = 12; ///< lumen narrowing to nothing at each end
constexpr double kSubmergedMm = 180.0;  ///< wanted fully submerged length (before a collapse)

/// Index of the path sample nearest to a point.
int nearestSample(const ColonPath& path, const Vec3& p) {
    int best = 0;
    double bestD = 1e30;
    for (std::size_t i = 0; i < path.samples().size(); ++i) {
        const double d = (path.samples()[i].p - p).norm();
        if (d < bestD)
            bestD = d, best = int(i);
    }
    return best;
}

bool bodyClear(const ColonPath& path, const ColonAnatomy& a) {
    for (const PathSample& s : path.samples())
        if (!colon_anatomy::keepsClearOfBody(s, a.wallMm, a.haloMm))
            return false;
    return true;
}

/// The path of the hard cases: the tangled sigmoid replaces the plain one; kissing brings
/// two sigmoid limbs together; touching loops then keep a septum. Retries jitter until the
/// tube keeps clear of the body (self-contact is intended here).
ColonPath hardPath(PhantomRandom& rng, const PhantomHardCases& hard, const ColonAnatomy& a) {
    ColonPath best;
    for (int attempt = 0; attempt < 40; ++attempt) {
        const double jitter = attempt < 39 ? 1.0 : 0.0;
        const std::vector<PathControlPoint> points =
            colon_anatomy::controlPoints(rng, jitter, hard.tangledSigmoid, hard.stomach);
        ColonPath path(points, kHardCasePathStepMm);
        if (hard.kissing) {
            const std::array<int, 4> limb = colon_anatomy::kissingLimbs(hard.tangledSigmoid);
            const auto s = [&](int control) {
                return path.samples()[nearestSample(path, points[control].p)].s;
            };
            path = PathContacts::bringTogether(path, s(limb[0]), s(limb[1]), s(limb[2]), s(limb[3]),
                                               kLoopPress);
        }
        path = PathContacts::keepApart(path, kLoopPress);
        best = path;
        if (bodyClear(path, a) && colon_anatomy::bendsGently(path.samples()))
            return path;
    }
    return best;
}

/// Arc-length range [first, last] of one segment.
std::pair<double, double> segmentSpan(const ColonPath& path, int segment) {
    double first = 1e30, last = -1e30;
    for (const PathSample& s : path.samples())
        if (s.segment == segment)
            first = std::min(first, s.s), last = std::max(last, s.s);
    return {first, last};
}

bool polypNear(const ColonAnatomy& a, double s0, double s1) {
    for (const PolypSpec& p : a.polyps) {
        const double s = a.path.samples()[p.sampleIndex].s;
        if (s > s0 - 15 && s < s1 + 15)
            return true;
    }
    return false;
}

/// Lumen radius factors: kCollapsedMm without lumen starting at arc length `start` (more
/// collapses multiply).
void collapseFrom(ColonAnatomy& a, double start) {
    if (a.lumenScaleAtSample.empty())
        a.lumenScaleAtSample.assign(a.path.samples().size(), 1.0);
    const double end = start + kCollapsedMm;
    for (std::size_t i = 0; i < a.path.samples().size(); ++i) {
        const double s = a.path.samples()[i].s;
        const double outside = std::max(start - s, s - end); // < 0 inside the collapse
        a.lumenScaleAtSample[i] *= std::clamp(outside / kCollapseTaperMm, 0.0, 1.0);
    }
}

/// Where the collapse goes: in the middle of the transverse colon, moved along until no
/// polyp is near.
void placeCollapse(ColonAnatomy& a) {
    const auto [first, last] = segmentSpan(a.path, kTransverse);
    double start = 0.5 * (first + last) - 0.5 * kCollapsedMm;
    for (int tries = 0; tries < 20 && polypNear(a, start, start + kCollapsedMm); ++tries)
        start += 10.0;
    collapseFrom(a, start);
}

/// Longest run of samples whose whole lumen lies below (more dependent than) `level`,
/// within the descending colon's neighbourhood: [first, last] sample indices.
std::pair<int, int> submergedRun(const ColonAnatomy& a, double level, int lo, int hi) {
    std::pair<int, int> best{0, -1};
    int start = -1;
    for (int i = lo; i <= hi; ++i) {
        const PathSample& s = a.path.samples()[std::size_t(i)];
        const bool under = s.p.y - s.radiusMm * a.lumenScale(i) > level + 0.5;
        if (under && start < 0)
            start = i;
        if ((!under || i == hi) && start >= 0) {
            const int end = under ? i : i - 1;
            if (end - start > best.second - best.first)
                best = {start, end};
            start = -1;
        }
    }
    return best;
}

/// The submerged stretch: a horizontal fluid level low enough that >= kSubmergedMm of the
/// descending colon lies wholly under it; the pool spans the path out to where the lumen
/// lies wholly above the level on both sides (a clean air-fluid level at each end).
/// Returns the arc lengths where the wholly submerged run begins and ends.
std::pair<double, double> placeSubmerged(ColonAnatomy& a) {
    const auto& samples = a.path.samples();
    const auto [first, last] = segmentSpan(a.path, kDescending);
    const int lo = std::max(0, a.path.indexAt(first - 120)), n = int(samples.size());
    const int hi = std::min(n - 1, a.path.indexAt(last + 120));
    double level = -1e9;
    for (int i = lo; i <= hi; ++i)
        level = std::max(level, samples[std::size_t(i)].p.y - samples[std::size_t(i)].radiusMm);
    std::pair<int, int> run{0, -1};
    for (; level > -100; level -= 0.5) {
        run = submergedRun(a, level, lo, hi);
        if ((run.second - run.first) * kHardCasePathStepMm >= kSubmergedMm)
            break;
    }
    int begin = run.first, end = run.second;
    const auto above = [&](int i) {
        const PathSample& s = samples[std::size_t(i)];
        return s.p.y + s.radiusMm < level;
    };
    while (begin > lo && !above(begin))
        --begin;
    while (end < hi && !above(end))
        ++end;
    a.levelPools.push_back({begin, end, level});
    a.levelPoolAtSample.assign(samples.size(), -1);
    for (int i = begin; i <= end; ++i)
        a.levelPoolAtSample[std::size_t(i)] = 0;
    return {samples[std::size_t(run.first)].s, samples[std::size_t(run.second)].s};
}

} // namespace

ColonAnatomy buildColonAnatomy(std::uint32_t seed, const PhantomHardCases& hard) {
    if (!hard.any())
        return buildColonAnatomy(seed);
    PhantomRandom rng(seed);
    ColonAnatomy a;
    a.path = hardPath(rng, hard, a);
    colon_anatomy::dressPath(rng, a);
    if (hard.submerged && hard.collapsed) {
        // Collapses close both ends of the submerged stretch: that fluid then touches no
        // gas at all, and lies on the route between two kept segments.
        const auto [begin, end] = placeSubmerged(a);
        collapseFrom(a, begin - kCollapseTaperMm - kCollapsedMm);
        collapseFrom(a, end + kCollapseTaperMm);
    } else if (hard.submerged) {
        placeSubmerged(a);
    } else if (hard.collapsed) {
        placeCollapse(a);
    }
    a.contacts = PathContacts::contacts(a.path);
    HardCaseDistractors::place(rng, hard, a);
    colon_anatomy::placePockets(rng, a);
    return a;
}

} // namespace wvc
