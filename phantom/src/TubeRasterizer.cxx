#include "TubeRasterizer.h"

#include "BodyModel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wvc {

namespace {
constexpr int kPieceSamples = 4; // 2 mm axis pieces at the 0.5 mm path step
}

TubeRasterizer::TubeRasterizer(const ColonAnatomy& anatomy, const VolumeGrid& grid)
    : anatomy_(anatomy), grid_(grid), piecesBySlice_(grid.nz), nearest_(grid.sliceSize()) {
    outerMm_ = anatomy.wallMm + anatomy.haloMm;
    const auto& samples = anatomy.path.samples();
    const int n = static_cast<int>(samples.size());
    for (int first = 0; first + 1 < n; first += kPieceSamples) {
        Piece piece;
        piece.first = first;
        piece.last = std::min(first + kPieceSamples, n - 1);
        const PathSample& a = samples[piece.first];
        const PathSample& b = samples[piece.last];
        piece.reach = std::max(a.radiusMm, b.radiusMm) + outerMm_ + 0.5;
        piece.zMin = std::min(a.p.z, b.p.z);
        piece.zMax = std::max(a.p.z, b.p.z);
        const int k0 = static_cast<int>(
            std::ceil((piece.zMin - piece.reach - grid.origin.z) / grid.spacing.z));
        const int k1 = static_cast<int>(
            std::floor((piece.zMax + piece.reach - grid.origin.z) / grid.spacing.z));
        for (int k = std::max(k0, 0); k <= std::min(k1, grid.nz - 1); ++k)
            piecesBySlice_[k].push_back(static_cast<int>(pieces_.size()));
        pieces_.push_back(piece);
    }
}

void TubeRasterizer::paintSlice(int k, std::int16_t* ct, std::uint8_t* lumen) {
    if (piecesBySlice_[k].empty())
        return;
    const float inf = std::numeric_limits<float>::infinity();
    std::fill(nearest_.begin(), nearest_.end(), Nearest{inf, inf, 0.0f, inf});
    for (int p : piecesBySlice_[k])
        scanPiece(pieces_[p], k);
    for (int j = 0; j < grid_.ny; ++j) {
        for (int i = 0; i < grid_.nx; ++i) {
            const int index = j * grid_.nx + i;
            if (nearest_[index].key < outerMm_)
                classify(index, grid_.point(i, j, k), ct[index], lumen[index]);
        }
    }
}

void TubeRasterizer::scanPiece(const Piece& piece, int k) {
    const PathSample& a = anatomy_.path.samples()[piece.first];
    const PathSample& b = anatomy_.path.samples()[piece.last];
    const double z = grid_.origin.z + k * grid_.spacing.z;
    const double dz = z - std::clamp(z, piece.zMin, piece.zMax);
    const double r2 = piece.reach * piece.reach - dz * dz;
    if (r2 <= 0)
        return;
    const double rxy = std::sqrt(r2);
    const auto range = [](double lo, double hi, double o, double sp, int n, int& i0, int& i1) {
        i0 = std::max(0, static_cast<int>(std::ceil((lo - o) / sp)));
        i1 = std::min(n - 1, static_cast<int>(std::floor((hi - o) / sp)));
    };
    int i0, i1, j0, j1;
    range(std::min(a.p.x, b.p.x) - rxy, std::max(a.p.x, b.p.x) + rxy, grid_.origin.x,
          grid_.spacing.x, grid_.nx, i0, i1);
    range(std::min(a.p.y, b.p.y) - rxy, std::max(a.p.y, b.p.y) + rxy, grid_.origin.y,
          grid_.spacing.y, grid_.ny, j0, j1);
    const Vec3 ab = b.p - a.p;
    const double ab2 = std::max(ab.dot(ab), 1e-12);
    // Two pieces this far apart along the path are two stretches (PathContacts::farAlong).
    const double farAlongMm = 3.2 * (piece.reach - anatomy_.haloMm - 0.5);
    for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
            const Vec3 p = grid_.point(i, j, k);
            const double t = std::clamp((p - a.p).dot(ab) / ab2, 0.0, 1.0);
            const double rho = (p - (a.p + ab * t)).norm();
            const double key = rho - (a.radiusMm + (b.radiusMm - a.radiusMm) * t);
            const auto s = static_cast<float>(a.s + (b.s - a.s) * t);
            Nearest& best = nearest_[j * grid_.nx + i];
            const bool far = std::fabs(s - best.s) > farAlongMm;
            if (key < best.key)
                best = {static_cast<float>(key), static_cast<float>(rho), s,
                        far ? best.key : best.otherKey};
            else if (far && key < best.otherKey)
                best.otherKey = static_cast<float>(key);
        }
    }
}

double TubeRasterizer::lumenRadius(const PathSample& c, double s, const Vec3& offset) const {
    const int i = anatomy_.path.indexAt(s);
    const int fold = anatomy_.foldAtSample[i];
    if (fold < 0)
        return c.radiusMm;
    const HaustralFold& f = anatomy_.folds[fold];
    const double u = (s - f.s) / f.halfWidthMm;
    if (std::fabs(u) >= 1.0)
        return c.radiusMm;
    const double theta = std::atan2(offset.dot(c.binormal), offset.dot(c.normal));
    const double modulation = 0.85 + 0.15 * std::cos(3.0 * theta + f.phase);
    return c.radiusMm * (1.0 - f.depthFraction * (1.0 - u * u) * modulation);
}

bool TubeRasterizer::inFluid(int sample, const Vec3& p, const Vec3& offset) const {
    if (offset.y > anatomy_.fluidLevelAtSample[std::size_t(sample)])
        return true;
    if (anatomy_.levelPoolAtSample.empty())
        return false;
    const int pool = anatomy_.levelPoolAtSample[std::size_t(sample)];
    return pool >= 0 && p.y > anatomy_.levelPools[std::size_t(pool)].levelY;
}

bool TubeRasterizer::inPolyp(const Vec3& p) const {
    for (const PolypSpec& polyp : anatomy_.polyps) {
        const double r = 0.5 * polyp.diameterMm;
        const Vec3 d = p - polyp.center;
        if (d.dot(d) < r * r)
            return true;
    }
    return false;
}

void TubeRasterizer::classify(int index, const Vec3& p, std::int16_t& ct,
                              std::uint8_t& lumen) const {
    const Nearest& n = nearest_[index];
    const int i = anatomy_.path.indexAt(n.s);
    const PathSample& c = anatomy_.path.samples()[i];
    const Vec3 offset = p - c.p;
    const double scale = anatomy_.lumenScale(i);
    const double radius = (n.rho - n.key) * scale;
    // Two loops pressed together: a septum thinner than a voxel along their bisector.
    const bool septum = n.key < 0 && n.otherKey - n.key < kLoopSeptumMm;
    if (n.key < 0 && !septum && n.rho < lumenRadius(c, n.s, offset) * scale) {
        if (inPolyp(p)) {
            ct = BodyModel::kSoftTissue;
            return;
        }
        lumen = 1;
        ct = inFluid(i, p, offset) ? BodyModel::kTaggedFluid : BodyModel::kAir;
    } else if (n.rho < radius + anatomy_.wallMm) {
        ct = BodyModel::kSoftTissue;
    } else if (ct == BodyModel::kSoftTissue && n.rho < radius + outerMm_) {
        ct = BodyModel::kFat; // pericolic fat, as thick around a collapsed stretch as elsewhere
    }
}

} // namespace wvc
