/// @file DistractorPainter.cxx
/// @brief Per-slice painting of the distractors within their bounding boxes.

#include "DistractorPainter.h"

#include "BodyModel.h"

#include <algorithm>
#include <cmath>

namespace wvc {

namespace {

constexpr auto label(PhantomDistractor d) {
    return static_cast<std::uint8_t>(d);
}

/// Distance from p to the segment [a, b].
double toSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.dot(ab), 1e-12), 0.0, 1.0);
    return (p - (a + ab * t)).norm();
}

/// Pixel index range [lo, hi] of the grid along one axis covering [from, to] mm.
void pixelRange(double from, double to, double origin, double spacing, int n, int& lo, int& hi) {
    lo = std::max(0, int(std::ceil((from - origin) / spacing)));
    hi = std::min(n - 1, int(std::floor((to - origin) / spacing)));
}

bool softOrFat(std::int16_t v) {
    return v == BodyModel::kSoftTissue || v == BodyModel::kFat;
}

} // namespace

DistractorPainter::DistractorPainter(const ColonAnatomy& anatomy, const VolumeGrid& grid)
    : anatomy_(anatomy), grid_(grid) {}

double DistractorPainter::stomachGasMl() const {
    return stomachGasVoxels_ * grid_.spacing.x * grid_.spacing.y * grid_.spacing.z / 1000.0;
}

void DistractorPainter::paintBeforeColon(int k, std::int16_t* ct, std::uint8_t* labels) {
    if (anatomy_.table)
        paintTable(ct, labels);
    if (anatomy_.stomach.present)
        paintStomach(k, ct, labels);
    for (const BowelLoopSpec& loop : anatomy_.contrastLoops)
        paintLoop(loop, k, ct, labels);
}

void DistractorPainter::paintStomach(int k, std::int16_t* ct, std::uint8_t* labels) {
    const StomachSpec& st = anatomy_.stomach;
    const Vec3 r = st.semiAxesMm;
    const double z = grid_.point(0, 0, k).z;
    const double dzOut = (z - st.center.z) / (r.z + st.wallMm);
    if (std::fabs(dzOut) >= 1)
        return;
    int i0, i1, j0, j1;
    pixelRange(st.center.x - r.x - st.wallMm, st.center.x + r.x + st.wallMm, grid_.origin.x,
               grid_.spacing.x, grid_.nx, i0, i1);
    pixelRange(st.center.y - r.y - st.wallMm, st.center.y + r.y + st.wallMm, grid_.origin.y,
               grid_.spacing.y, grid_.ny, j0, j1);
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            const Vec3 p = grid_.point(i, j, k);
            const Vec3 d = p - st.center;
            const double in =
                std::pow(d.x / r.x, 2) + std::pow(d.y / r.y, 2) + std::pow(d.z / r.z, 2);
            const double out = std::pow(d.x / (r.x + st.wallMm), 2) +
                               std::pow(d.y / (r.y + st.wallMm), 2) + dzOut * dzOut;
            std::int16_t& v = ct[j * grid_.nx + i];
            if (out >= 1 || !softOrFat(v))
                continue;
            labels[j * grid_.nx + i] = label(PhantomDistractor::Stomach);
            if (in >= 1) {
                v = kOrganWall;
            } else if (p.y > st.fluidLevelY) {
                v = kStomachContents;
            } else {
                v = BodyModel::kAir;
                ++stomachGasVoxels_;
            }
        }
}

void DistractorPainter::paintLoop(const BowelLoopSpec& loop, int k, std::int16_t* ct,
                                  std::uint8_t* labels) {
    const double z = grid_.point(0, 0, k).z;
    const double reach = loop.radiusMm + loop.wallMm;
    double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30;
    std::vector<std::size_t> near;
    for (std::size_t n = 0; n + 1 < loop.axis.size(); ++n) {
        const Vec3& a = loop.axis[n];
        const Vec3& b = loop.axis[n + 1];
        if (std::min(a.z, b.z) - reach > z || std::max(a.z, b.z) + reach < z)
            continue;
        near.push_back(n);
        x0 = std::min({x0, a.x, b.x}), x1 = std::max({x1, a.x, b.x});
        y0 = std::min({y0, a.y, b.y}), y1 = std::max({y1, a.y, b.y});
    }
    if (near.empty())
        return;
    int i0, i1, j0, j1;
    pixelRange(x0 - reach, x1 + reach, grid_.origin.x, grid_.spacing.x, grid_.nx, i0, i1);
    pixelRange(y0 - reach, y1 + reach, grid_.origin.y, grid_.spacing.y, grid_.ny, j0, j1);
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            const Vec3 p = grid_.point(i, j, k);
            double d = 1e30;
            for (std::size_t n : near)
                d = std::min(d, toSegment(p, loop.axis[n], loop.axis[n + 1]));
            std::int16_t& v = ct[j * grid_.nx + i];
            if (d >= reach || !(softOrFat(v) || v == kOrganWall))
                continue;
            v = d < loop.radiusMm ? kOralContrast : kOrganWall;
            labels[j * grid_.nx + i] = label(PhantomDistractor::SmallBowelContrast);
        }
}

void DistractorPainter::paintTable(std::int16_t* ct, std::uint8_t* labels) {
    // A carbon-fibre table 6 mm under the body's back, 12 mm thick, with two air channels.
    const double top = BodyModel::kBodySemiY + 6, bottom = top + 12;
    int j0, j1;
    pixelRange(top, bottom, grid_.origin.y, grid_.spacing.y, grid_.ny, j0, j1);
    for (int j = j0; j <= j1; ++j)
        for (int i = 0; i < grid_.nx; ++i) {
            const Vec3 p = grid_.point(i, j, 0);
            if (std::fabs(p.x) > 160)
                continue;
            const bool channel =
                p.y > top + 3 && p.y < bottom - 3 && std::fabs(p.x) > 15 && std::fabs(p.x) < 120;
            ct[j * grid_.nx + i] = channel ? BodyModel::kAir : kTable;
            labels[j * grid_.nx + i] = label(PhantomDistractor::Table);
        }
}

void DistractorPainter::paintAfterColon(int k, std::int16_t* ct, std::uint8_t* lumen,
                                        std::uint8_t* labels) {
    const RectalTubeSpec& tube = anatomy_.rectalTube;
    if (!tube.present)
        return;
    const double z = grid_.point(0, 0, k).z;
    const double reach = tube.coreMm + tube.wallMm;
    const double balloonReach = tube.balloonMm + 1.0;
    const bool nearTube = z >= std::min(tube.tip.z, tube.outside.z) - reach &&
                          z <= std::max(tube.tip.z, tube.outside.z) + reach;
    const bool nearBalloon = std::fabs(z - tube.balloonCenter.z) < balloonReach;
    if (!nearTube && !nearBalloon)
        return;
    for (int j = 0; j < grid_.ny; ++j)
        for (int i = 0; i < grid_.nx; ++i) {
            const Vec3 p = grid_.point(i, j, k);
            const std::size_t v = std::size_t(j) * grid_.nx + i;
            // The balloon's membrane, thinner than a voxel, where it lies in the lumen.
            const double shell = std::fabs((p - tube.balloonCenter).norm() - tube.balloonMm);
            if (nearBalloon && shell < 0.3 && lumen[v])
                ct[v] = BodyModel::kSoftTissue;
            if (!nearTube)
                continue;
            const double d = toSegment(p, tube.tip, tube.outside);
            if (d >= reach)
                continue;
            ct[v] = d < tube.coreMm ? BodyModel::kAir : kCatheterWall;
            lumen[v] = 0;
            labels[v] = label(PhantomDistractor::RectalTube);
        }
}

} // namespace wvc
