#include "wvc/reading/SurfaceElements.h"

#include "WallMeshAreas.h"

#include "wvc/core/Error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace wvc {

namespace {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

std::uint64_t fnv(std::uint64_t h, std::uint64_t value) {
    for (int b = 0; b < 8; ++b) {
        h ^= (value >> (8 * b)) & 0xffu;
        h *= kFnvPrime;
    }
    return h;
}

/// Steps of the hit attribution: about a third of a voxel, at most six voxels (a grazing ray
/// reaches opacity 0.5 far along the wall).
constexpr double kMarchStepVoxels = 0.34;
constexpr int kMarchSteps = 18;

/// The voxel whose centre is nearest index coordinates `p`.
std::array<int, 3> roundedIndex(const glm::dvec3& p) {
    return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)),
            static_cast<int>(std::lround(p.z))};
}

/// Halvings of the last march step to find where the ray enters the wall (1/24 voxel).
constexpr int kCrossingBisections = 3;

} // namespace

SurfaceElements::SurfaceElements(const LumenGrid& grid) : grid_(grid) {
    if (!grid.voxels || grid.dims[0] < 1 || grid.dims[1] < 1 || grid.dims[2] < 1)
        throw InputError("surface elements: the lumen mask is empty");
    if (grid.voxelCount() >= std::numeric_limits<std::uint32_t>::max())
        throw InputError("surface elements: the lumen mask has too many voxels");
    for (double s : grid.spacingMm)
        if (!(s > 0.0) || !std::isfinite(s))
            throw InputError("surface elements: the lumen mask's spacing is not positive");
    scan();
}

void SurfaceElements::scan() {
    findBoundaryVoxels();
    std::array<int, 3> lo = grid_.dims, hi{-1, -1, -1};
    for (int e = 0; e < count(); ++e) {
        const auto v = voxel(e);
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], v[a]);
            hi[a] = std::max(hi[a], v[a]);
        }
    }
    WallMeshAreas mesh = WallMeshAreas::compute(
        grid_, lo, hi, count(), [this](const glm::dvec3& p) { return nearestElement(p); },
        [this](int e) { return normal_[static_cast<std::size_t>(e)]; });
    // A boundary voxel that no piece of the wall is nearest to (a corner voxel of the
    // staircase, recessed behind its neighbours) carries no wall: it is not an element.
    std::vector<std::uint32_t> voxels;
    std::vector<glm::vec3> normals;
    for (std::size_t e = 0; e < voxel_.size(); ++e) {
        if (!(mesh.areaMm2[e] > 0.0f))
            continue;
        voxels.push_back(voxel_[e]);
        normals.push_back(mesh.normal[e] != glm::vec3(0.0f) ? mesh.normal[e] : normal_[e]);
        area_.push_back(mesh.areaMm2[e]);
        totalArea_ += mesh.areaMm2[e];
    }
    voxel_ = std::move(voxels);
    normal_ = std::move(normals);
    indexRows();
    int unused = 0;
    if (count() > 0)
        neighbours(0, unused); // built now, not on the first frame
}

void SurfaceElements::findBoundaryVoxels() {
    const auto& d = grid_.dims;
    static const int face[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                   {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    for (int k = 0; k < d[2]; ++k)
        for (int j = 0; j < d[1]; ++j) {
            const std::uint8_t* row = grid_.voxels + grid_.linear(0, j, k);
            for (int i = 0; i < d[0]; ++i) {
                if (!row[i])
                    continue;
                bool wall = false;
                for (const auto& f : face) {
                    const int a = i + f[0], b = j + f[1], c = k + f[2];
                    if (grid_.inside(a, b, c) && !grid_.voxels[grid_.linear(a, b, c)]) {
                        wall = true;
                        break;
                    }
                }
                if (wall) {
                    voxel_.push_back(static_cast<std::uint32_t>(grid_.linear(i, j, k)));
                    normal_.push_back(maskNormal(i, j, k));
                }
            }
        }
    indexRows();
}

void SurfaceElements::indexRows() {
    const auto& d = grid_.dims;
    const auto nx = static_cast<std::uint32_t>(d[0]);
    rowStart_.assign(static_cast<std::size_t>(d[1]) * d[2] + 1, 0);
    signature_ = fnv(fnv(fnv(kFnvOffset, d[0]), d[1]), d[2]);
    std::size_t e = 0;
    for (std::size_t row = 0; row + 1 < rowStart_.size(); ++row) {
        rowStart_[row] = static_cast<std::uint32_t>(e);
        while (e < voxel_.size() && voxel_[e] / nx == row)
            signature_ = fnv(signature_, voxel_[e++]);
    }
    rowStart_.back() = static_cast<std::uint32_t>(voxel_.size());
}

glm::vec3 SurfaceElements::maskNormal(int i, int j, int k) const {
    // Sobel-Zucker: central differences along each axis, smoothed (1 2 1) x (1 2 1) across.
    // Beyond the grid's border the mask is taken as at the border (the border is not wall).
    const auto& d = grid_.dims;
    auto m = [&](int a, int b, int c) -> double {
        return grid_.voxels[grid_.linear(std::clamp(a, 0, d[0] - 1), std::clamp(b, 0, d[1] - 1),
                                         std::clamp(c, 0, d[2] - 1))] != 0;
    };
    static const int w[3] = {1, 2, 1};
    glm::dvec3 g(0.0);
    for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b) {
            const double weight = w[a + 1] * w[b + 1];
            g.x += weight * (m(i + 1, j + a, k + b) - m(i - 1, j + a, k + b));
            g.y += weight * (m(i + a, j + 1, k + b) - m(i + a, j - 1, k + b));
            g.z += weight * (m(i + a, j + b, k + 1) - m(i + a, j + b, k - 1));
        }
    g /= glm::dvec3(grid_.spacingMm[0], grid_.spacingMm[1], grid_.spacingMm[2]);
    double len = glm::length(g);
    if (len < 1e-9) { // a thin sliver: the faces towards the wall decide
        g = glm::dvec3(m(i + 1, j, k) - m(i - 1, j, k), m(i, j + 1, k) - m(i, j - 1, k),
                       m(i, j, k + 1) - m(i, j, k - 1));
        len = glm::length(g);
    }
    // Towards more lumen; a voxel with wall on two opposite sides gets no preferred side.
    return len > 1e-9 ? glm::vec3(g / len) : glm::vec3(0.0f);
}

void SurfaceElements::rowRange(int j, int k, int i0, int i1, int& first, int& last) const {
    first = last = 0;
    if (j < 0 || k < 0 || j >= grid_.dims[1] || k >= grid_.dims[2])
        return;
    const std::size_t row =
        static_cast<std::size_t>(j) + static_cast<std::size_t>(grid_.dims[1]) * k;
    const auto begin = voxel_.begin() + rowStart_[row];
    const auto end = voxel_.begin() + rowStart_[row + 1];
    const auto rowBase = static_cast<std::uint32_t>(grid_.linear(0, j, k));
    const auto lo =
        std::lower_bound(begin, end, rowBase + static_cast<std::uint32_t>(std::max(0, i0)));
    const auto hi =
        std::upper_bound(lo, end, rowBase + static_cast<std::uint32_t>(std::max(0, i1)));
    first = static_cast<int>(lo - voxel_.begin());
    last = static_cast<int>(hi - voxel_.begin());
}

int SurfaceElements::find(int i, int j, int k) const {
    if (!grid_.inside(i, j, k))
        return -1;
    int first = 0, last = 0;
    rowRange(j, k, i, i, first, last);
    return first < last ? first : -1;
}

std::array<int, 3> SurfaceElements::voxel(int element) const {
    const std::uint32_t v = voxel_[static_cast<std::size_t>(element)];
    const auto nx = static_cast<std::uint32_t>(grid_.dims[0]);
    const auto ny = static_cast<std::uint32_t>(grid_.dims[1]);
    return {static_cast<int>(v % nx), static_cast<int>((v / nx) % ny),
            static_cast<int>(v / (nx * ny))};
}

glm::dvec3 SurfaceElements::positionMm(int element) const {
    const auto v = voxel(element);
    return {grid_.originMm[0] + v[0] * grid_.spacingMm[0],
            grid_.originMm[1] + v[1] * grid_.spacingMm[1],
            grid_.originMm[2] + v[2] * grid_.spacingMm[2]};
}

double SurfaceElements::elementSizeMm() const {
    return (grid_.spacingMm[0] + grid_.spacingMm[1] + grid_.spacingMm[2]) / 3.0;
}

bool SurfaceElements::wallEntry(glm::dvec3 q, const glm::dvec3& step, std::array<int, 3>& v,
                                glm::dvec3& entry) const {
    v = roundedIndex(q);
    // `inLumen` and `inWall` bracket the point where the ray enters the mask's wall.
    glm::dvec3 inLumen = q, inWall = q;
    bool found = false;
    if (grid_.lumen(v[0], v[1], v[2])) { // forward to the last lumen voxel before the wall
        for (int n = 0; n < kMarchSteps; ++n) {
            inLumen = q;
            q += step;
            const auto w = roundedIndex(q);
            if (!grid_.inside(w[0], w[1], w[2]))
                break;
            if (!grid_.voxels[grid_.linear(w[0], w[1], w[2])]) {
                inWall = q;
                found = true;
                break;
            }
            v = w;
        }
    } else { // back towards the eye to the first lumen voxel
        for (int n = 0; n < kMarchSteps && !found; ++n) {
            inWall = q;
            q -= step;
            const auto w = roundedIndex(q);
            if (grid_.lumen(w[0], w[1], w[2])) {
                v = w;
                inLumen = q;
                found = true;
            }
        }
    }
    for (int n = 0; found && n < kCrossingBisections; ++n) {
        const glm::dvec3 mid = 0.5 * (inLumen + inWall);
        const auto w = roundedIndex(mid);
        (grid_.lumen(w[0], w[1], w[2]) ? inLumen : inWall) = mid;
    }
    entry = 0.5 * (inLumen + inWall);
    return found;
}

int SurfaceElements::elementAtHit(const glm::dvec3& hitMm, const glm::dvec3& rayDir) const {
    const glm::dvec3 spacing(grid_.spacingMm[0], grid_.spacingMm[1], grid_.spacingMm[2]);
    const glm::dvec3 origin(grid_.originMm[0], grid_.originMm[1], grid_.originMm[2]);
    glm::dvec3 step = rayDir / spacing; // index units per mm
    const double longest = std::max({std::abs(step.x), std::abs(step.y), std::abs(step.z)});
    if (!(longest > 0.0))
        return -1;
    step *= kMarchStepVoxels / longest;
    std::array<int, 3> v{};
    glm::dvec3 entry(0.0);
    if (!wallEntry((hitMm - origin) / spacing, step, v, entry))
        return -1;
    // The wall point: where the ray enters the mask's wall (the surface whose area the
    // elements carry), not the rendered hit, which may lie a fraction of a voxel off it.
    const glm::dvec3 wallMm = origin + entry * spacing;
    int e = find(v[0], v[1], v[2]);
    if (e < 0) {
        static const int face[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                       {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
        double bestD = std::numeric_limits<double>::max();
        for (const auto& f : face) {
            const int c = find(v[0] + f[0], v[1] + f[1], v[2] + f[2]);
            const double dist = c < 0 ? bestD : glm::distance(positionMm(c), wallMm);
            if (dist < bestD) {
                bestD = dist;
                e = c;
            }
        }
        if (e < 0)
            return -1;
    }
    return nearestAlongWall(e, wallMm, rayDir);
}

int SurfaceElements::nearestAlongWall(int e, const glm::dvec3& hitMm, const glm::dvec3& ray) const {
    // The lumen voxel in front of a grazing hit lies up the ray from the wall point the hit
    // shows; its neighbours along the wall, not beyond the hit, lead to the element under it.
    const double slack = 0.75 * elementSizeMm();
    glm::dvec3 d = positionMm(e) - hitMm;
    double best = glm::dot(d, d);
    for (int step = 0; step < 4; ++step) {
        int count = 0, next = -1;
        const std::uint32_t* list = neighbours(e, count);
        for (int i = 0; i < count; ++i) {
            d = positionMm(static_cast<int>(list[i])) - hitMm;
            const double d2 = glm::dot(d, d);
            if (d2 < best && glm::dot(d, ray) <= slack) {
                best = d2;
                next = static_cast<int>(list[i]);
            }
        }
        if (next < 0)
            break;
        e = next;
    }
    return e;
}

int SurfaceElements::nearestElement(const glm::dvec3& pointMm) const {
    const glm::dvec3 q =
        (pointMm - glm::dvec3(grid_.originMm[0], grid_.originMm[1], grid_.originMm[2])) /
        glm::dvec3(grid_.spacingMm[0], grid_.spacingMm[1], grid_.spacingMm[2]);
    const int ci = static_cast<int>(std::lround(q.x)), cj = static_cast<int>(std::lround(q.y)),
              ck = static_cast<int>(std::lround(q.z));
    for (int reach = 1; reach <= 2; ++reach) {
        int best = -1;
        double bestD = std::numeric_limits<double>::max();
        for (int c = ck - reach; c <= ck + reach; ++c)
            for (int b = cj - reach; b <= cj + reach; ++b) {
                int first = 0, last = 0;
                rowRange(b, c, ci - reach, ci + reach, first, last);
                for (int e = first; e < last; ++e) {
                    const double dist = glm::distance(positionMm(e), pointMm);
                    if (dist < bestD) {
                        bestD = dist;
                        best = e;
                    }
                }
            }
        if (best >= 0)
            return best;
    }
    return -1;
}

void SurfaceElements::buildNeighbours() const {
    neighbourStart_.assign(voxel_.size() + 1, 0);
    neighbourList_.clear();
    neighbourList_.reserve(voxel_.size() * 8);
    for (int e = 0; e < count(); ++e) {
        neighbourStart_[static_cast<std::size_t>(e)] =
            static_cast<std::uint32_t>(neighbourList_.size());
        const auto v = voxel(e);
        for (int c = v[2] - 1; c <= v[2] + 1; ++c)
            for (int b = v[1] - 1; b <= v[1] + 1; ++b) {
                int first = 0, last = 0;
                rowRange(b, c, v[0] - 1, v[0] + 1, first, last);
                for (int n = first; n < last; ++n)
                    if (n != e)
                        neighbourList_.push_back(static_cast<std::uint32_t>(n));
            }
    }
    neighbourStart_.back() = static_cast<std::uint32_t>(neighbourList_.size());
}

const std::uint32_t* SurfaceElements::neighbours(int element, int& n) const {
    std::call_once(neighboursOnce_, [this] { buildNeighbours(); });
    const std::uint32_t first = neighbourStart_[static_cast<std::size_t>(element)];
    n = static_cast<int>(neighbourStart_[static_cast<std::size_t>(element) + 1] - first);
    return neighbourList_.data() + first;
}

bool SurfaceElements::clearLine(const glm::dvec3& from, const glm::dvec3& to) const {
    const LumenGrid& g = grid_;
    const double step = 0.5 * std::min({g.spacingMm[0], g.spacingMm[1], g.spacingMm[2]});
    const double length = glm::distance(from, to);
    const double until = length - 1.5 * elementSizeMm();
    for (double t = 0.0; t < until; t += step) {
        const glm::dvec3 p = from + (to - from) * (t / length);
        int ijk[3];
        for (int a = 0; a < 3; ++a)
            ijk[a] = static_cast<int>(std::lround((p[a] - g.originMm[a]) / g.spacingMm[a]));
        if (!g.lumen(ijk[0], ijk[1], ijk[2]))
            return false;
    }
    return true;
}

} // namespace wvc
