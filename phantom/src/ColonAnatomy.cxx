#include "ColonAnatomy.h"

#include "BodyModel.h"
#include "PhantomRandom.h"

#include <algorithm>
#include <cmath>

namespace wvc {

namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kNoFluid = 1e9;
constexpr double kPathStepMm = 0.5;

/// The base path (LPS mm, volume center at 0): rectum low in the posterior pelvis, sigmoid
/// loop, descending colon on the patient's left (+x), splenic flexure high left, transverse
/// colon sagging anteriorly (-y), hepatic flexure, ascending colon on the right, cecum.
struct BasePoint {
    double x, y, z;
    int segment;
};
const BasePoint kBasePath[] = {
    {0, 28, -150, kRectum},
    {0, 32, -122, kRectum},
    {2, 24, -96, kSigmoid},
    {-16, 0, -84, kSigmoid},
    {-14, -34, -76, kSigmoid},
    {-2, -48, -50, kSigmoid},
    {30, -45, -42, kSigmoid},
    {46, -30, -70, kSigmoid},
    {40, -18, -100, kSigmoid},
    {64, 0, -108, kSigmoid},
    {82, 22, -80, kDescending},
    {92, 36, -45, kDescending},
    {95, 40, 0, kDescending},
    {95, 38, 48, kSplenicFlexure},
    {88, 24, 90, kSplenicFlexure},
    {68, -8, 106, kTransverse},
    {40, -55, 88, kTransverse},
    {0, -75, 60, kTransverse},
    {-40, -55, 84, kHepaticFlexure},
    {-74, -14, 100, kHepaticFlexure},
    {-92, 20, 82, kAscending},
    {-95, 32, 40, kAscending},
    {-95, 30, 0, kCecum},
    {-88, 20, -40, kCecum},
    {-80, 10, -62, kCecum},
};
const double kSegmentRadius[kSegmentCount] = {21, 13.5, 16, 17, 19, 19, 21, 23.5};

/// The tangled variant of the sigmoid (replaces kBasePath[2..9]): a redundant sigmoid of
/// about 45 cm in two loops stacked in the pelvis, the lower one dipping almost to the
/// rectum's level, the loops lying against each other.
const BasePoint kTangledSigmoid[] = {
    {6, 18, -98, kSigmoid},     {-18, -4, -92, kSigmoid},   {-42, -22, -108, kSigmoid},
    {-44, -46, -132, kSigmoid}, {-16, -58, -146, kSigmoid}, {18, -52, -146, kSigmoid},
    {40, -30, -132, kSigmoid},  {34, -8, -116, kSigmoid},   {8, -22, -104, kSigmoid},
    {-22, -40, -84, kSigmoid},  {-14, -62, -66, kSigmoid},  {20, -64, -72, kSigmoid},
    {46, -44, -90, kSigmoid},   {60, -14, -104, kSigmoid},  {64, 0, -108, kSigmoid},
};
constexpr int kSigmoidFirst = 2, kSigmoidEnd = 10; ///< kBasePath's sigmoid points
/// The splenic flexure's top and the transverse colon (kBasePath[13..17]) hang this much
/// lower when there is a stomach above them.
constexpr int kStomachRoomFirst = 13, kStomachRoomEnd = 18;
constexpr double kStomachRoomMm = 40.0;

PathControlPoint jittered(PhantomRandom& rng, const BasePoint& b, double amount) {
    PathControlPoint c;
    c.p = Vec3(b.x + amount * rng.uniform(-5, 5), b.y + amount * rng.uniform(-5, 5),
               b.z + amount * rng.uniform(-5, 5));
    c.radiusMm = kSegmentRadius[b.segment] * (1.0 + amount * rng.uniform(-0.06, 0.06));
    c.segment = b.segment;
    return c;
}

bool keepsClearOfItself(const std::vector<PathSample>& s, double wallMm) {
    const std::size_t stride = 8; // 4 mm
    for (std::size_t i = 0; i < s.size(); i += stride) {
        for (std::size_t j = i + stride; j < s.size(); j += stride) {
            const double reach = s[i].radiusMm + s[j].radiusMm + 2 * wallMm + 4;
            if (s[j].s - s[i].s < 1.6 * reach)
                continue; // neighbours along the path
            if ((s[i].p - s[j].p).norm() < reach)
                return false;
        }
    }
    return true;
}

} // namespace

/// Every bend's radius of curvature (from tangents 4 mm apart) is at least 85% of the
/// tube radius, so the path stays central and the tube does not fold over itself.
bool colon_anatomy::bendsGently(const std::vector<PathSample>& s) {
    const std::size_t stride = 4;
    for (std::size_t i = stride; i + stride < s.size(); ++i) {
        const double turn = (s[i + stride].tangent - s[i - stride].tangent).norm();
        const double ds = s[i + stride].s - s[i - stride].s;
        if (turn * 0.85 * s[i].radiusMm > ds)
            return false;
    }
    return true;
}

/// The lumen and wall stay clear of the spine and the lungs and inside the volume; wall
/// and pericolic fat stay inside the body's soft-tissue interior.
bool colon_anatomy::keepsClearOfBody(const PathSample& p, double wallMm, double haloMm) {
    const double tube = p.radiusMm + wallMm;
    const double dySpine = p.p.y - BodyModel::kVertebraY;
    const double spineClear = BodyModel::kVertebraRadius + tube + 2;
    if (p.p.x * p.p.x + dySpine * dySpine < spineClear * spineClear)
        return false;
    if (!BodyModel::insideInterior(p.p.x, p.p.y, tube + haloMm + 2))
        return false;
    return p.p.z + tube < BodyModel::lungFloorMinZ() - 8 && p.p.z - tube > -175;
}

namespace {

std::vector<HaustralFold> placeFolds(PhantomRandom& rng, const ColonPath& path) {
    std::vector<HaustralFold> folds;
    double s = 40.0 + rng.uniform(0, 10);
    while (s < path.lengthMm() - 25) {
        HaustralFold f;
        f.s = s;
        f.halfWidthMm = 0.5 * rng.uniform(2.0, 4.0);
        f.depthFraction = rng.uniform(0.2, 0.4);
        f.phase = rng.uniform(0, 2 * kPi);
        folds.push_back(f);
        s += rng.uniform(25, 35);
    }
    return folds;
}

/// Marks each sample with the fold whose crest lies within reach of it.
std::vector<int> foldsPerSample(const ColonPath& path, const std::vector<HaustralFold>& folds) {
    std::vector<int> at(path.samples().size(), -1);
    for (std::size_t f = 0; f < folds.size(); ++f) {
        const double reach = folds[f].halfWidthMm + path.stepMm();
        const int i0 = path.indexAt(folds[f].s - reach);
        const int i1 = path.indexAt(folds[f].s + reach);
        for (int i = i0; i <= i1; ++i)
            at[i] = static_cast<int>(f);
    }
    return at;
}

/// Arc-length range [first, last] of the samples of one segment.
void segmentRange(const ColonPath& path, int segment, double& first, double& last) {
    first = 1e30;
    last = -1e30;
    for (const PathSample& s : path.samples()) {
        if (s.segment == segment) {
            first = std::min(first, s.s);
            last = std::max(last, s.s);
        }
    }
}

/// Arc length midway between the two folds around `s` (so the polyp sits between folds).
double betweenFolds(const std::vector<HaustralFold>& folds, double s) {
    for (std::size_t f = 0; f + 1 < folds.size(); ++f)
        if (folds[f].s <= s && s < folds[f + 1].s)
            return 0.5 * (folds[f].s + folds[f + 1].s);
    return s;
}

PolypSpec placePolyp(PhantomRandom& rng, const ColonAnatomy& a, int segment, double diameter) {
    double first = 0, last = 0;
    segmentRange(a.path, segment, first, last);
    const double s = betweenFolds(a.folds, first + (last - first) * rng.uniform(0.3, 0.7));
    PolypSpec p;
    p.segment = segment;
    p.sampleIndex = a.path.indexAt(s);
    p.diameterMm = diameter;
    const PathSample& c = a.path.samples()[p.sampleIndex];
    // A wall direction on the non-dependent (anterior, -y) side, turned by a random angle.
    const double angle = rng.uniform(-1.0, 1.0);
    Vec3 up = Vec3(0, -1, 0) - c.tangent * (-c.tangent.y);
    up = up.normalized();
    const Vec3 side = c.tangent.cross(up);
    const Vec3 dir = (up * std::cos(angle) + side * std::sin(angle)).normalized();
    p.center = c.p + dir * (c.radiusMm - 0.35 * diameter);
    return p;
}

/// Fraction of a circle of radius 1 beyond the chord at distance u from the center.
double segmentFraction(double u) {
    return (std::acos(u) - u * std::sqrt(1 - u * u)) / kPi;
}

/// Chord distance (fraction of the radius) that leaves `fraction` of the circle beyond it.
double chordForFraction(double fraction) {
    double lo = 0, hi = 1;
    for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (lo + hi);
        (segmentFraction(mid) > fraction ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

FluidPoolSpec placePool(PhantomRandom& rng, const ColonPath& path, int segment) {
    double first = 0, last = 0;
    segmentRange(path, segment, first, last);
    const double len = last - first;
    FluidPoolSpec pool;
    pool.segment = segment;
    pool.firstIndex = path.indexAt(first + len * rng.uniform(0.1, 0.25));
    pool.lastIndex = path.indexAt(last - len * rng.uniform(0.1, 0.25));
    pool.fillFraction = rng.uniform(0.22, 0.38);
    return pool;
}

std::vector<double> fluidLevels(const ColonPath& path, const std::vector<FluidPoolSpec>& pools) {
    std::vector<double> level(path.samples().size(), kNoFluid);
    const double taperMm = 12.0;
    for (const FluidPoolSpec& pool : pools) {
        const double s0 = path.samples()[pool.firstIndex].s;
        const double s1 = path.samples()[pool.lastIndex].s;
        for (int i = pool.firstIndex; i <= pool.lastIndex; ++i) {
            const PathSample& c = path.samples()[i];
            const double edge = std::min(c.s - s0, s1 - c.s) / taperMm;
            const double w = std::clamp(edge, 0.0, 1.0);
            const double fraction = pool.fillFraction * std::sqrt(w);
            if (fraction > 0.005)
                level[i] = c.radiusMm * chordForFraction(fraction);
        }
    }
    return level;
}

bool pocketFits(const GasPocketSpec& g, const ColonAnatomy& a) {
    for (const PathSample& s : a.path.samples()) {
        const double clear = s.radiusMm + a.wallMm + a.haloMm + g.radiusMm + 6;
        if ((s.p - g.center).norm() < clear)
            return false;
    }
    for (const GasPocketSpec& o : a.pockets)
        if ((o.center - g.center).norm() < o.radiusMm + g.radiusMm + 4)
            return false;
    for (const BowelLoopSpec& loop : a.contrastLoops)
        for (const Vec3& p : loop.axis)
            if ((p - g.center).norm() < loop.radiusMm + loop.wallMm + g.radiusMm + 4)
                return false;
    if (a.stomach.present) {
        const Vec3 d = g.center - a.stomach.center;
        const Vec3& r = a.stomach.semiAxesMm;
        const double grow = a.stomach.wallMm + g.radiusMm + 6;
        const double q = std::pow(d.x / (r.x + grow), 2) + std::pow(d.y / (r.y + grow), 2) +
                         std::pow(d.z / (r.z + grow), 2);
        if (q < 1.0)
            return false;
    }
    return true;
}

} // namespace

void colon_anatomy::placePockets(PhantomRandom& rng, ColonAnatomy& a) {
    const int wanted = rng.uniformInt(6, 8);
    for (int attempt = 0; attempt < 2000 && static_cast<int>(a.pockets.size()) < wanted;
         ++attempt) {
        GasPocketSpec g;
        g.center = Vec3(rng.uniform(-60, 60), rng.uniform(-50, 25), rng.uniform(-45, 55));
        g.radiusMm = rng.uniform(5, 12);
        if (pocketFits(g, a))
            a.pockets.push_back(g);
    }
}

namespace {

ColonPath validPath(PhantomRandom& rng, double wallMm, double haloMm) {
    for (int attempt = 0; attempt < 40; ++attempt) {
        ColonPath path(colon_anatomy::controlPoints(rng, 1.0, false, false), kPathStepMm);
        if (colonPathIsValid(path, wallMm, haloMm))
            return path;
    }
    // the base path is valid
    return ColonPath(colon_anatomy::controlPoints(rng, 0.0, false, false), kPathStepMm);
}

} // namespace

std::vector<PathControlPoint> colon_anatomy::controlPoints(PhantomRandom& rng, double jitter,
                                                           bool tangledSigmoid, bool stomach) {
    std::vector<PathControlPoint> points;
    const int count = int(sizeof kBasePath / sizeof kBasePath[0]);
    for (int b = 0; b < count; ++b) {
        if (tangledSigmoid && b == kSigmoidFirst)
            for (const BasePoint& t : kTangledSigmoid)
                points.push_back(jittered(rng, t, jitter));
        if (tangledSigmoid && b >= kSigmoidFirst && b < kSigmoidEnd)
            continue;
        BasePoint base = kBasePath[b];
        // The stomach lies above the transverse colon: room for it under the diaphragm.
        if (stomach && b >= kStomachRoomFirst && b < kStomachRoomEnd)
            base.z -= kStomachRoomMm;
        points.push_back(jittered(rng, base, jitter));
    }
    return points;
}

std::array<int, 4> colon_anatomy::kissingLimbs(bool tangledSigmoid) {
    // Plain sigmoid: its first limb (control points 3-4) and its last (7-8) close the loop
    // over its apex. Tangled: the lower loop's two limbs (points 4-5 and 8-9).
    if (tangledSigmoid)
        return {kSigmoidFirst + 2, kSigmoidFirst + 3, kSigmoidFirst + 6, kSigmoidFirst + 7};
    return {3, 4, 7, 8};
}

void colon_anatomy::dressPath(PhantomRandom& rng, ColonAnatomy& a) {
    a.folds = placeFolds(rng, a.path);
    a.foldAtSample = foldsPerSample(a.path, a.folds);
    a.polyps.push_back(placePolyp(rng, a, kSigmoid, 6.0));
    a.polyps.push_back(placePolyp(rng, a, kDescending, 8.0));
    a.polyps.push_back(placePolyp(rng, a, kTransverse, 10.0));
    a.polyps.push_back(placePolyp(rng, a, kAscending, 7.0));
    a.pools.push_back(placePool(rng, a.path, kDescending));
    a.pools.push_back(placePool(rng, a.path, kAscending));
    if (rng.uniform() < 0.5)
        a.pools.push_back(placePool(rng, a.path, kRectum));
    a.fluidLevelAtSample = fluidLevels(a.path, a.pools);
}

const char* colonSegmentName(int segment) {
    static const char* const names[kSegmentCount] = {
        "rectum",     "sigmoid",         "descending", "splenic flexure",
        "transverse", "hepatic flexure", "ascending",  "cecum"};
    return segment >= 0 && segment < kSegmentCount ? names[segment] : "unknown";
}

bool colonPathIsValid(const ColonPath& path, double wallMm, double haloMm) {
    for (const PathSample& s : path.samples())
        if (!colon_anatomy::keepsClearOfBody(s, wallMm, haloMm))
            return false;
    return colon_anatomy::bendsGently(path.samples()) && keepsClearOfItself(path.samples(), wallMm);
}

ColonAnatomy buildColonAnatomy(std::uint32_t seed) {
    PhantomRandom rng(seed);
    ColonAnatomy a;
    a.path = validPath(rng, a.wallMm, a.haloMm);
    colon_anatomy::dressPath(rng, a);
    colon_anatomy::placePockets(rng, a);
    return a;
}

} // namespace wvc
