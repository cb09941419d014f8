#include "wvc/phantom/Phantom.h"

#include "BodyModel.h"
#include "ColonAnatomy.h"
#include "DistractorPainter.h"
#include "ScanArtefacts.h"
#include "TubeRasterizer.h"
#include "VolumeFilters.h"

#include "wvc/core/Error.h"

#include <vtkImageData.h>

#include <algorithm>
#include <cstring>

namespace wvc {

namespace {

constexpr double kNoiseSigmaHu = 18.0;
constexpr double kBlurSigmaVoxels = 0.6;

vtkSmartPointer<vtkImageData> newVolume(const VolumeGrid& g, int vtkType) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(g.nx, g.ny, g.nz);
    image->SetSpacing(g.spacing.x, g.spacing.y, g.spacing.z);
    image->SetOrigin(g.origin.x, g.origin.y, g.origin.z);
    image->AllocateScalars(vtkType, 1);
    return image;
}

/// Body, spine and (above their floor) lungs for slice k; the lung-free slice is cached.
void paintBackground(const VolumeGrid& g, int k, std::vector<std::int16_t>& plain,
                     std::int16_t* slice) {
    const double z = g.point(0, 0, k).z;
    const bool lungs = z >= BodyModel::lungFloorMinZ();
    if (!lungs && !plain.empty()) {
        std::copy(plain.begin(), plain.end(), slice);
        return;
    }
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            const Vec3 p = g.point(i, j, k);
            slice[j * g.nx + i] = BodyModel::background(p.x, p.y, lungs ? z : -1e9);
        }
    if (!lungs)
        plain.assign(slice, slice + g.sliceSize());
}

void paintPockets(const VolumeGrid& g, int k, const std::vector<GasPocketSpec>& pockets,
                  std::int16_t* slice, std::uint8_t* labels) {
    const double z = g.point(0, 0, k).z;
    for (const GasPocketSpec& pocket : pockets) {
        const double dz = z - pocket.center.z;
        const double r2 = pocket.radiusMm * pocket.radiusMm - dz * dz;
        if (r2 <= 0)
            continue;
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                const Vec3 p = g.point(i, j, k);
                const double dx = p.x - pocket.center.x, dy = p.y - pocket.center.y;
                std::int16_t& v = slice[j * g.nx + i];
                if (dx * dx + dy * dy < r2 && v == BodyModel::kSoftTissue) {
                    v = BodyModel::kAir;
                    if (labels)
                        labels[j * g.nx + i] =
                            static_cast<std::uint8_t>(PhantomDistractor::SmallBowelGas);
                }
            }
    }
}

std::array<double, 3> toArray(const Vec3& v) {
    return {v.x, v.y, v.z};
}

std::array<double, 3> toIjk(const VolumeGrid& g, const Vec3& p) {
    return {(p.x - g.origin.x) / g.spacing.x, (p.y - g.origin.y) / g.spacing.y,
            (p.z - g.origin.z) / g.spacing.z};
}

void fillPathTruth(const ColonAnatomy& a, const VolumeGrid& g, PhantomTruth& t) {
    const auto& samples = a.path.samples();
    for (std::size_t i = 0; i < samples.size(); ++i) {
        t.centerlineMm.push_back(toArray(samples[i].p));
        t.centerlineIjk.push_back(toIjk(g, samples[i].p));
        t.radiiMm.push_back(samples[i].radiusMm);
        if (t.segments.empty() || t.segments.back().name != colonSegmentName(samples[i].segment))
            t.segments.push_back({colonSegmentName(samples[i].segment), static_cast<int>(i), 0});
        t.segments.back().lastIndex = static_cast<int>(i);
    }
}

/// Runs of consecutive samples for which `in(i)` holds, as ranges with their lengths.
template <class Fn> std::vector<PhantomPathRange> runsOf(const ColonAnatomy& a, Fn in) {
    std::vector<PhantomPathRange> runs;
    const int n = static_cast<int>(a.path.samples().size());
    for (int i = 0; i < n; ++i) {
        if (!in(i))
            continue;
        if (runs.empty() || runs.back().lastIndex != i - 1)
            runs.push_back({i, i, 0});
        runs.back().lastIndex = i;
        runs.back().lengthMm = (runs.back().lastIndex - runs.back().firstIndex) * a.path.stepMm();
    }
    return runs;
}

void fillHardCaseTruth(const ColonAnatomy& a, PhantomTruth& t) {
    const auto& samples = a.path.samples();
    t.collapsedRanges = runsOf(a, [&](int i) { return a.lumenScale(i) < 0.01; });
    t.submergedRanges = runsOf(a, [&](int i) {
        if (a.levelPoolAtSample.empty() || a.levelPoolAtSample[std::size_t(i)] < 0 ||
            a.lumenScale(i) < 0.999)
            return false;
        const PathSample& s = samples[std::size_t(i)];
        const double level = a.levelPools[std::size_t(a.levelPoolAtSample[std::size_t(i)])].levelY;
        return s.p.y - s.radiusMm > level;
    });
    for (const PathContact& c : a.contacts)
        t.contactRanges.push_back(
            {a.path.indexAt(c.firstBeginS), a.path.indexAt(c.firstEndS), c.lengthMm});
}

void fillTruth(const ColonAnatomy& a, const VolumeGrid& g, PhantomTruth& t) {
    t.dims = {g.nx, g.ny, g.nz};
    t.spacingMm = toArray(g.spacing);
    t.originMm = toArray(g.origin);
    fillPathTruth(a, g, t);
    for (const PolypSpec& p : a.polyps)
        t.polyps.push_back(
            {colonSegmentName(p.segment), toArray(p.center), toIjk(g, p.center), p.diameterMm});
    for (const FluidPoolSpec& p : a.pools)
        t.fluidPools.push_back(
            {colonSegmentName(p.segment), p.firstIndex, p.lastIndex, p.fillFraction});
    for (const GasPocketSpec& p : a.pockets)
        t.smallBowelPockets.push_back({toArray(p.center), p.radiusMm});
    const auto* lumen = static_cast<const std::uint8_t*>(t.trueLumen->GetScalarPointer());
    t.lumenVoxels = std::count(lumen, lumen + g.voxelCount(), std::uint8_t(1));
}

} // namespace

const char* phantomSizeName(PhantomSize size) {
    switch (size) {
    case PhantomSize::Full:
        return "full";
    case PhantomSize::Medium:
        return "medium";
    case PhantomSize::Small:
        return "small";
    }
    return "medium";
}

PhantomSize parsePhantomSize(const std::string& name) {
    if (name == "full")
        return PhantomSize::Full;
    if (name == "medium")
        return PhantomSize::Medium;
    if (name == "small")
        return PhantomSize::Small;
    throw InputError("unknown phantom size '" + name + "' (use full, medium or small)");
}

void phantomGrid(PhantomSize size, std::array<int, 3>& dims, std::array<double, 3>& spacing,
                 std::array<double, 3>& origin) {
    if (size == PhantomSize::Full) {
        dims = {512, 512, 361};
        spacing = {0.7, 0.7, 1.0};
    } else if (size == PhantomSize::Medium) {
        dims = {256, 256, 180};
        spacing = {1.4, 1.4, 2.0};
    } else {
        dims = {128, 128, 90};
        spacing = {2.8, 2.8, 4.0};
    }
    for (int a = 0; a < 3; ++a)
        origin[a] = -0.5 * (dims[a] - 1) * spacing[a];
}

Phantom generatePhantom(const PhantomOptions& options, const Progress& progress) {
    std::array<int, 3> dims;
    std::array<double, 3> sp, org;
    phantomGrid(options.size, dims, sp, org);
    const VolumeGrid g{dims[0], dims[1], dims[2], Vec3(sp[0], sp[1], sp[2]),
                       Vec3(org[0], org[1], org[2])};
    progress("phantom: anatomy", 0.0);
    const ColonAnatomy anatomy = buildColonAnatomy(options.seed, options.hard);
    Phantom phantom;
    phantom.ct = newVolume(g, VTK_SHORT);
    phantom.truth.trueLumen = newVolume(g, VTK_UNSIGNED_CHAR);
    auto* ct = static_cast<std::int16_t*>(phantom.ct->GetScalarPointer());
    auto* lumen = static_cast<std::uint8_t*>(phantom.truth.trueLumen->GetScalarPointer());
    std::memset(lumen, 0, g.voxelCount());
    std::uint8_t* labels = nullptr;
    if (options.hard.any()) {
        phantom.truth.distractors = newVolume(g, VTK_UNSIGNED_CHAR);
        labels = static_cast<std::uint8_t*>(phantom.truth.distractors->GetScalarPointer());
        std::memset(labels, 0, g.voxelCount());
    }
    TubeRasterizer tube(anatomy, g);
    DistractorPainter distractors(anatomy, g);
    std::vector<std::int16_t> plainSlice;
    for (int k = 0; k < g.nz; ++k) {
        progress.check();
        const std::size_t offset = k * g.sliceSize();
        std::int16_t* slice = ct + offset;
        std::uint8_t* sliceLabels = labels ? labels + offset : nullptr;
        paintBackground(g, k, plainSlice, slice);
        if (labels)
            distractors.paintBeforeColon(k, slice, sliceLabels);
        paintPockets(g, k, anatomy.pockets, slice, sliceLabels);
        tube.paintSlice(k, slice, lumen + offset);
        if (labels)
            distractors.paintAfterColon(k, slice, lumen + offset, sliceLabels);
        if (k % 16 == 0)
            progress("phantom: slices", static_cast<double>(k) / g.nz);
    }
    progress("phantom: blur", 0.0);
    progress.check();
    const double s = kBlurSigmaVoxels;
    VolumeFilters::gaussianBlur(ct, g, Vec3(s, s, s));
    progress("phantom: noise", 0.0);
    progress.check();
    if (!options.artefacts.noiseless)
        VolumeFilters::addNoise(ct, g.voxelCount(), kNoiseSigmaHu,
                                options.seed * 2654435761u + 97u);
    fillTruth(anatomy, g, phantom.truth);
    phantom.truth.size = phantomSizeName(options.size);
    phantom.truth.seed = options.seed;
    phantom.truth.hard = options.hard;
    fillHardCaseTruth(anatomy, phantom.truth);
    phantom.truth.stomachGasMl = distractors.stomachGasMl();
    phantom.truth.artefacts = options.artefacts;
    if (options.artefacts.any()) {
        progress("phantom: scan artefacts", 0.0);
        progress.check();
        ScanArtefacts::apply(phantom, options.artefacts, options.seed, s * g.spacing.z);
    }
    progress("phantom: done", 1.0);
    return phantom;
}

} // namespace wvc
