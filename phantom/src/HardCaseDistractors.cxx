/// @file HardCaseDistractors.cxx
/// @brief Placement searches for the stomach and the small-bowel loops; the catheter's axis.

#include "HardCaseDistractors.h"

#include "BodyModel.h"
#include "PhantomRandom.h"

#include <algorithm>
#include <cmath>

namespace wvc {

namespace {

constexpr int kContrastLoops = 4;

/// Whether a point with a reach (radius + wall) stays in the body's soft-tissue interior,
/// off the spine and under the lungs.
bool roomFor(const Vec3& p, double reach) {
    const double dy = p.y - BodyModel::kVertebraY;
    const double spine = BodyModel::kVertebraRadius + reach + 4;
    return BodyModel::insideInterior(p.x, p.y, reach + 4) && p.x * p.x + dy * dy > spine * spine &&
           p.z + reach < BodyModel::lungFloorMinZ() - 5 && p.z - reach > -170;
}

/// Whether an ellipsoid grown by `grow` mm along each semi-axis holds p.
bool inGrownEllipsoid(const Vec3& p, const Vec3& c, const Vec3& r, double grow) {
    const Vec3 d = p - c;
    return std::pow(d.x / (r.x + grow), 2) + std::pow(d.y / (r.y + grow), 2) +
               std::pow(d.z / (r.z + grow), 2) <
           1.0;
}

/// Points on an ellipsoid's surface (a latitude-longitude net).
std::vector<Vec3> ellipsoidNet(const Vec3& c, const Vec3& r) {
    std::vector<Vec3> net;
    for (int lat = 0; lat <= 12; ++lat)
        for (int lon = 0; lon < 24; ++lon) {
            const double theta = M_PI * lat / 12, phi = 2 * M_PI * lon / 24;
            net.emplace_back(c.x + r.x * std::sin(theta) * std::cos(phi),
                             c.y + r.y * std::sin(theta) * std::sin(phi),
                             c.z + r.z * std::cos(theta));
        }
    return net;
}

bool stomachFits(const StomachSpec& st, const ColonAnatomy& a) {
    const Vec3 outer(st.semiAxesMm.x + st.wallMm, st.semiAxesMm.y + st.wallMm,
                     st.semiAxesMm.z + st.wallMm);
    const std::vector<Vec3> net = ellipsoidNet(st.center, outer);
    for (const Vec3& p : net)
        if (!roomFor(p, 2))
            return false;
    for (const PathSample& s : a.path.samples()) {
        if (inGrownEllipsoid(s.p, st.center, outer, 0))
            return false;
        const double clear = s.radiusMm + a.wallMm + a.haloMm + 3;
        for (const Vec3& p : net)
            if ((p - s.p).norm() < clear)
                return false;
    }
    return true;
}

/// The stomach under the left hemidiaphragm: the first candidate (high and left first) that
/// fits, shrunk when none does. Gas fills it above a fluid level at 35 % of its height.
StomachSpec placeStomach(const ColonAnatomy& a) {
    StomachSpec st;
    for (double scale : {1.0, 0.95, 0.9, 0.85, 0.8, 0.75, 0.7})
        for (double z : {104.0, 98.0, 92.0})
            for (double x : {40.0, 30.0, 20.0, 50.0, 10.0})
                for (double y : {-10.0, 0.0, 10.0, -20.0, 20.0}) {
                    st.center = Vec3(x, y, z);
                    st.semiAxesMm = Vec3(62 * scale, 46 * scale, 34 * scale);
                    if (stomachFits(st, a)) {
                        st.present = true;
                        st.fluidLevelY = y + 0.5 * st.semiAxesMm.y;
                        return st;
                    }
                }
    return st;
}

/// Unit vector perpendicular to tangent t, closest to `want`.
Vec3 perpendicular(const Vec3& t, const Vec3& want) {
    return (want - t * want.dot(t)).normalized();
}

/// The axis of a loop lying against the colon along [s - 35, s + 35] on side `side` (a
/// direction), then curling away from it for 40 mm at both ends.
std::vector<Vec3> loopAlongColon(const ColonAnatomy& a, double s, const Vec3& side, double radiusMm,
                                 double wallMm) {
    std::vector<Vec3> axis;
    const auto& samples = a.path.samples();
    for (double u = -75; u <= 75; u += 1.0) {
        const double along = std::clamp(u, -35.0, 35.0);
        const PathSample& c = samples[std::size_t(a.path.indexAt(s + along))];
        const Vec3 dir = perpendicular(c.tangent, side);
        const double touch =
            c.radiusMm * a.lumenScale(a.path.indexAt(s + along)) + a.wallMm + wallMm + radiusMm;
        const double beyond = std::fabs(u) - 35.0;
        Vec3 p = c.p + dir * touch;
        if (beyond > 0)
            p = p + c.tangent * (u > 0 ? 0.5 * beyond : -0.5 * beyond) + dir * (0.8 * beyond);
        axis.push_back(p);
    }
    return axis;
}

bool loopFits(const BowelLoopSpec& loop, double anchorS, const ColonAnatomy& a) {
    const double reach = loop.radiusMm + loop.wallMm;
    for (const Vec3& p : loop.axis) {
        if (!roomFor(p, reach))
            return false;
        if (a.stomach.present && inGrownEllipsoid(p, a.stomach.center, a.stomach.semiAxesMm,
                                                  a.stomach.wallMm + reach + 3))
            return false;
        for (const BowelLoopSpec& other : a.contrastLoops)
            for (const Vec3& q : other.axis)
                if ((p - q).norm() < reach + other.radiusMm + other.wallMm + 3)
                    return false;
        for (std::size_t i = 0; i < a.path.samples().size(); ++i) {
            const PathSample& s = a.path.samples()[i];
            // Against the stretch it lies along the loop may touch the colon's wall (walls
            // pressed together), never cut into it; elsewhere it keeps clear of the fat.
            const double touching = s.radiusMm * a.lumenScale(int(i)) + a.wallMm + reach - 0.5;
            const double clear = std::fabs(s.s - anchorS) < 80
                                     ? touching
                                     : reach + s.radiusMm + a.wallMm + a.haloMm + 3;
            if ((p - s.p).norm() < clear)
                return false;
        }
    }
    return true;
}

/// Four loops: beneath (dependent to) the transverse and the ascending colon, beside the
/// sigmoid and the descending colon.
void placeContrastLoops(PhantomRandom& rng, ColonAnatomy& a) {
    const int segments[kContrastLoops] = {kTransverse, kSigmoid, kAscending, kDescending};
    for (int n = 0; n < kContrastLoops; ++n) {
        double first = 1e30, last = -1e30;
        for (const PathSample& s : a.path.samples())
            if (s.segment == segments[n])
                first = std::min(first, s.s), last = std::max(last, s.s);
        const bool beneath = n % 2 == 0;
        for (int attempt = 0; attempt < 40; ++attempt) {
            BowelLoopSpec loop;
            loop.radiusMm = rng.uniform(9, 12);
            const double s = first + (last - first) * rng.uniform(0.2, 0.8);
            const Vec3& t = a.path.samples()[std::size_t(a.path.indexAt(s))].tangent;
            const double turn = rng.uniform(-1.0, 1.0);
            const Vec3 down(0, 1, 0);
            const Vec3 lateral = perpendicular(t, t.cross(down));
            const Vec3 side =
                beneath ? down + lateral * (0.4 * turn) : lateral * (turn < 0 ? -1 : 1);
            loop.axis = loopAlongColon(a, s, side, loop.radiusMm, loop.wallMm);
            if (loopFits(loop, s, a)) {
                a.contrastLoops.push_back(loop);
                break;
            }
        }
    }
}

/// The catheter enters along the rectum's axis from below; its tip and balloon sit in the
/// rectum 30 and 22 mm up the path.
RectalTubeSpec placeRectalTube(const ColonAnatomy& a) {
    RectalTubeSpec tube;
    const auto& s = a.path.samples();
    const PathSample& start = s.front();
    tube.present = true;
    tube.tip = s[std::size_t(a.path.indexAt(30.0))].p;
    tube.outside = start.p - start.tangent * 90.0;
    tube.balloonCenter = s[std::size_t(a.path.indexAt(22.0))].p;
    tube.balloonMm = 0.55 * start.radiusMm;
    return tube;
}

} // namespace

void HardCaseDistractors::place(PhantomRandom& rng, const PhantomHardCases& hard, ColonAnatomy& a) {
    if (hard.stomach)
        a.stomach = placeStomach(a);
    if (hard.oralContrast)
        placeContrastLoops(rng, a);
    if (hard.rectalTube)
        a.rectalTube = placeRectalTube(a);
    a.table = hard.table;
}

} // namespace wvc
