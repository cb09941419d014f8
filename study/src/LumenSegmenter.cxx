/// @file LumenSegmenter.cxx
/// @brief Gas threshold, body and lung removal, colon selection, electronic cleansing.

#include "wvc/study/LumenSegmenter.h"

#include "CatheterChannel.h"
#include "FluidLevels.h"
#include "GasRegionClassifier.h"
#include "LumenComponents.h"
#include "LumenVolumeOps.h"
#include "RegionMap.h"

#include "wvc/core/Error.h"

#include <vtkDataArray.h>
#include <vtkImageCast.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <thread>

namespace wvc {

namespace {

// Bits of the per-voxel flag volume.
constexpr std::uint8_t kGas = 1, kOutside = 2, kLumen = 4, kFluid = 8, kNearLumen = 16,
                       kNearFluid = 32, kScratch = 64;

/// The region table's name of a gas region's kind ("" for those not listed).
std::string gasRegionName(GasRegionKind kind) {
    switch (kind) {
    case GasRegionKind::Colon:
        return "colon gas";
    case GasRegionKind::Lung:
        return "lung";
    case GasRegionKind::Stomach:
        return "stomach";
    case GasRegionKind::Minor:
        return "small gas region";
    case GasRegionKind::Small:
        break;
    }
    return "";
}

std::string formatMl(double ml) {
    std::ostringstream s;
    s.precision(ml < 10 ? 2 : 0);
    s << std::fixed << ml << " mL";
    return s.str();
}

/// @brief One segmentation run: owns the smoothed HU and the flag volume.
class Segmentation {
public:
    Segmentation(vtkImageData* ct, const std::array<double, 9>& axesLps,
                 const LumenSegmenter::Options& o, const Progress& p);
    LumenSegmentation run();

private:
    void markOutside();
    void keepLargestBody();
    void removeCatheter();
    void selectGas();
    void growBoundary();
    void cleanse();
    void findDown();
    FluidLevels::Down supineDown() const;
    void fillHoles();
    vtkSmartPointer<vtkImageData> makeMask();
    void step(double fraction) const {
        progress_.check();
        progress_("segment", fraction);
    }
    double voxelsToMl(double voxels) const { return voxels * voxelMm3_ / 1000.0; }

    vtkSmartPointer<vtkImageData> ct_;
    LumenGrid g_;
    LumenSegmenter::Options o_;
    Progress progress_;
    int threads_;
    int siAxis_ = 2;
    std::array<int, 3> keptLo_{}, keptHi_{}; ///< bounding box of the kept gas
    int superiorFace_ = 5;                   ///< face index (LumenComponents::Component::touches)
    std::array<double, 9> axesLps_{};
    std::array<int, 3> bodyLo_{}, bodyHi_{}; ///< bounding box of the body
    FluidLevels::Down down_;
    double spacing_[3] = {1, 1, 1};
    double voxelMm3_ = 1.0;
    std::vector<std::int16_t> smooth_;
    std::vector<std::uint8_t> flags_;
    LumenStats stats_;
    std::unique_ptr<RegionMap> regions_;
};

vtkSmartPointer<vtkImageData> asShortImage(vtkImageData* ct) {
    if (!ct || !ct->GetPointData() || !ct->GetPointData()->GetScalars())
        throw InputError("the CT volume has no voxel values");
    int dims[3];
    ct->GetDimensions(dims);
    if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
        throw InputError("the CT volume is not 3D (" + std::to_string(dims[0]) + "x" +
                         std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " voxels)");
    if (ct->GetScalarType() == VTK_SHORT && ct->GetNumberOfScalarComponents() == 1)
        return ct;
    auto cast = vtkSmartPointer<vtkImageCast>::New();
    cast->SetInputData(ct);
    cast->SetOutputScalarTypeToShort();
    cast->ClampOverflowOn();
    cast->Update();
    vtkSmartPointer<vtkImageData> out = cast->GetOutput();
    return out;
}

Segmentation::Segmentation(vtkImageData* ct, const std::array<double, 9>& axesLps,
                           const LumenSegmenter::Options& o, const Progress& p)
    : ct_(asShortImage(ct)), o_(o), progress_(p), axesLps_(axesLps) {
    int dims[3];
    ct_->GetDimensions(dims);
    g_ = {dims[0], dims[1], dims[2]};
    ct_->GetSpacing(spacing_);
    voxelMm3_ = std::abs(spacing_[0] * spacing_[1] * spacing_[2]);
    threads_ = o.threads > 0 ? o.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    // The superior-inferior axis is the voxel axis most aligned with LPS z.
    for (int a = 0; a < 3; ++a)
        if (std::abs(axesLps[3 * a + 2]) > std::abs(axesLps[3 * siAxis_ + 2]))
            siAxis_ = a;
    superiorFace_ = 2 * siAxis_ + (axesLps[3 * siAxis_ + 2] >= 0 ? 1 : 0);
    const double* origin = ct_->GetOrigin();
    const int* extent = ct_->GetExtent();
    std::array<double, 3> originMm{};
    for (int a = 0; a < 3; ++a)
        originMm[size_t(a)] = origin[a] + extent[2 * a] * spacing_[a];
    regions_ = std::make_unique<RegionMap>(
        g_, originMm, std::array<double, 3>{spacing_[0], spacing_[1], spacing_[2]});
}

LumenSegmentation Segmentation::run() {
    step(0.0);
    const auto* hu = static_cast<const std::int16_t*>(ct_->GetScalarPointer());
    smooth_ = LumenVolumeOps::smoothBinomial(hu, g_, threads_);
    flags_.assign(g_.voxels(), 0);
    step(0.15);
    markOutside();
    step(0.3);
    selectGas();
    removeCatheter();
    step(0.5);
    growBoundary();
    step(0.6);
    cleanse();
    step(0.85);
    fillHoles();
    step(0.95);
    vtkSmartPointer<vtkImageData> mask = makeMask();
    LumenSegmentation result{mask, stats_, regions_->paint(ct_), regions_->regions()};
    step(1.0);
    return result;
}

void Segmentation::markOutside() {
    const auto limit = std::int16_t(std::clamp(o_.outsideHu, -32768.0, 32767.0));
    LumenVolumeOps::parallelFor(g_.nz, threads_, [&](int k0, int k1) {
        for (std::size_t v = g_.index(0, 0, k0); v < g_.index(0, 0, k1); ++v)
            flags_[v] = smooth_[v] < limit ? kScratch : 0;
    });
    // Within each axial plane, low density connected to the plane's border is outside air.
    const bool planeIsK = siAxis_ == 2, planeIsJ = siAxis_ == 1;
    LumenComponents low(flags_, g_, kScratch, !planeIsJ, !planeIsK, threads_);
    std::vector<char> outside(low.components().size(), 0);
    for (std::size_t c = 0; c < outside.size(); ++c) {
        const auto& t = low.components()[c].touches;
        outside[c] = siAxis_ == 0 ? (t[2] || t[3] || t[4] || t[5])
                     : planeIsJ   ? (t[0] || t[1] || t[4] || t[5])
                                  : (t[0] || t[1] || t[2] || t[3]);
    }
    low.paint(flags_, outside, kOutside);
    keepLargestBody();
    const auto gas = std::int16_t(std::clamp(o_.gasHu, -32768.0, 32767.0));
    LumenVolumeOps::parallelFor(g_.nz, threads_, [&](int k0, int k1) {
        for (std::size_t v = g_.index(0, 0, k0); v < g_.index(0, 0, k1); ++v) {
            std::uint8_t f = flags_[v] & kOutside;
            if (!f && smooth_[v] < gas)
                f |= kGas;
            flags_[v] = f;
        }
    });
}

void Segmentation::keepLargestBody() {
    // The body is the largest connected region not of outside air: the table, its air
    // channels and whatever else lies beside the patient are outside too.
    for (auto& f : flags_)
        f = (f & kOutside) ? f : std::uint8_t(f | kScratch);
    LumenComponents regions(flags_, g_, kScratch, true, true, threads_);
    const auto& cs = regions.components();
    std::size_t body = 0;
    for (std::size_t c = 1; c < cs.size(); ++c)
        if (cs[c].voxels > cs[body].voxels)
            body = c;
    std::vector<char> beside(cs.size(), 1);
    if (!cs.empty()) {
        beside[body] = 0;
        bodyLo_ = cs[body].lo;
        bodyHi_ = cs[body].hi;
    }
    stats_.outsideObjects = int(cs.size()) - (cs.empty() ? 0 : 1);
    regions.paint(flags_, beside, kOutside);
    for (auto& f : flags_)
        f &= std::uint8_t(~kScratch);
    if (stats_.outsideObjects)
        stats_.notes.push_back("left out " + std::to_string(stats_.outsideObjects) +
                               " object(s) beside the body (the CT table, ...): the body is "
                               "the largest connected region");
}

void Segmentation::removeCatheter() {
    const CatheterChannel::Result channel =
        CatheterChannel::remove(flags_, g_, {spacing_[0], spacing_[1], spacing_[2]}, siAxis_,
                                kLumen, kOutside, o_.catheterMm);
    stats_.catheterVoxels = channel.voxels;
    stats_.catheterEnd = channel.innerEnd;
    if (channel.voxels)
        stats_.notes.push_back("took out a rectal catheter's air channel (" +
                               formatMl(voxelsToMl(double(channel.voxels))) + ", narrower than " +
                               std::to_string(int(o_.catheterMm)) +
                               " mm and leading out of the body)");
}

void Segmentation::selectGas() {
    LumenComponents comps(flags_, g_, kGas, true, true, threads_);
    stats_.gasComponents = int(comps.components().size());
    if (comps.components().empty())
        throw NoColonError("no colon found: no gas inside the body");
    step(0.4);
    GasRegionClassifier::Context context;
    context.smoothHu = &smooth_;
    context.grid = g_;
    context.spacing = {spacing_[0], spacing_[1], spacing_[2]};
    context.axesLps = axesLps_;
    context.superiorFace = superiorFace_;
    context.bodyLo = bodyLo_;
    context.bodyHi = bodyHi_;
    const std::vector<GasRegionKind> kinds =
        GasRegionClassifier(context, o_).classify(comps, stats_);
    std::vector<char> keep(kinds.size(), 0);
    std::vector<std::string> names(kinds.size());
    for (std::size_t c = 0; c < kinds.size(); ++c) {
        keep[c] = kinds[c] == GasRegionKind::Colon;
        names[c] = gasRegionName(kinds[c]);
    }
    regions_->add(comps, names, keep);
    long long largest = 0;
    for (std::size_t c = 0; c < keep.size(); ++c)
        largest = std::max(largest, keep[c] ? comps.components()[c].voxels : 0LL);
    if (!stats_.componentsKept || voxelsToMl(double(largest)) < o_.minColonMl)
        throw NoColonError("no colon found: the largest gas region inside the body (" +
                           formatMl(voxelsToMl(double(largest))) + ", " +
                           std::to_string(stats_.lungComponents) +
                           " lung region(s) left out) is smaller than " + formatMl(o_.minColonMl));
    comps.paint(flags_, keep, kLumen);
    keptLo_ = {g_.nx, g_.ny, g_.nz};
    keptHi_ = {-1, -1, -1};
    for (std::size_t c = 0; c < keep.size(); ++c)
        for (int a = 0; a < 3 && keep[c]; ++a) {
            keptLo_[a] = std::min(keptLo_[a], comps.components()[c].lo[a]);
            keptHi_[a] = std::max(keptHi_[a], comps.components()[c].hi[a]);
        }
}

void Segmentation::growBoundary() {
    // Only voxels within growVoxels of the kept gas's bounding box can join.
    std::array<int, 3> lo{}, hi{};
    const int n[3] = {g_.nx, g_.ny, g_.nz};
    for (int a = 0; a < 3; ++a) {
        lo[a] = std::max(0, keptLo_[a] - o_.growVoxels);
        hi[a] = std::min(n[a] - 1, keptHi_[a] + o_.growVoxels);
    }
    const LumenGrid box{hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1};
    const auto limit = std::int16_t(std::clamp(o_.boundaryHu, -32768.0, 32767.0));
    std::vector<std::uint8_t> grow(box.voxels(), 0);
    const std::size_t sy = std::size_t(g_.nx), sz = sy * g_.ny;
    for (int it = 0; it < o_.growVoxels; ++it) {
        LumenVolumeOps::parallelFor(box.nz, threads_, [&](int k0, int k1) {
            for (int k = lo[2] + k0; k < lo[2] + k1; ++k)
                for (int j = lo[1]; j <= hi[1]; ++j)
                    for (int i = lo[0]; i <= hi[0]; ++i) {
                        const std::size_t v = g_.index(i, j, k);
                        if ((flags_[v] & (kLumen | kOutside)) || smooth_[v] >= limit)
                            continue;
                        grow[box.index(i - lo[0], j - lo[1], k - lo[2])] =
                            (i > 0 && (flags_[v - 1] & kLumen)) ||
                            (i + 1 < g_.nx && (flags_[v + 1] & kLumen)) ||
                            (j > 0 && (flags_[v - sy] & kLumen)) ||
                            (j + 1 < g_.ny && (flags_[v + sy] & kLumen)) ||
                            (k > 0 && (flags_[v - sz] & kLumen)) ||
                            (k + 1 < g_.nz && (flags_[v + sz] & kLumen));
                    }
        });
        for (int k = lo[2]; k <= hi[2]; ++k)
            for (int j = lo[1]; j <= hi[1]; ++j) {
                std::uint8_t* mark = &grow[box.index(0, j - lo[1], k - lo[2])];
                std::uint8_t* f = &flags_[g_.index(lo[0], j, k)];
                for (int i = 0; i < box.nx; ++i) {
                    f[i] |= mark[i] ? kLumen : 0;
                    stats_.gasVoxels += it + 1 == o_.growVoxels && (f[i] & kLumen);
                    mark[i] = 0;
                }
            }
    }
}

FluidLevels::Down Segmentation::supineDown() const {
    // Lying supine, down is posterior: LPS +y, along the voxel axis closest to it.
    FluidLevels::Down down;
    for (int a = 0; a < 3; ++a)
        if (std::abs(axesLps_[3 * a + 1]) > std::abs(axesLps_[3 * down.axis + 1]))
            down.axis = a;
    down.sign = axesLps_[3 * down.axis + 1] >= 0 ? 1 : -1;
    return down;
}

void Segmentation::findDown() {
    const long long minVotes = std::max<long long>(20, (long long)(50.0 / voxelMm3_));
    down_ = FluidLevels::inferDown(flags_, g_, kLumen, kFluid, o_.levelReachVoxels, minVotes,
                                   supineDown(), threads_);
    stats_.downAxis = down_.axis;
    stats_.downSign = down_.sign;
    static const char* const names[3][2] = {
        {"right", "left"}, {"anterior", "posterior"}, {"inferior", "superior"}};
    const double* axis = &axesLps_[size_t(3 * down_.axis)];
    int lps = 0;
    for (int c = 1; c < 3; ++c)
        if (std::abs(axis[c]) > std::abs(axis[lps]))
            lps = c;
    const bool positive = axis[lps] * down_.sign > 0;
    const std::string side = names[lps][positive ? 1 : 0];
    stats_.notes.push_back(down_.inferred
                               ? "air-fluid levels lie " + side + " of the gas: that side is down"
                               : "no air-fluid levels to tell which way is down: taken as " + side +
                                     " (patient supine)");
}

void Segmentation::cleanse() {
    const auto fluid = std::int16_t(std::clamp(o_.fluidHu, -32768.0, 32767.0));
    for (std::size_t v = 0; v < flags_.size(); ++v)
        if (smooth_[v] > fluid && !(flags_[v] & (kOutside | kLumen)))
            flags_[v] |= kFluid;
    findDown();
    LumenVolumeOps::dilateBit(flags_, g_, kLumen, kNearLumen, o_.rimVoxels, threads_);
    LumenComponents pools(flags_, g_, kFluid, true, true, threads_);
    const std::vector<FluidLevels::Level> levels =
        FluidLevels::levels(pools, flags_, g_, {spacing_[0], spacing_[1], spacing_[2]}, kLumen,
                            down_, o_.levelReachVoxels);
    const std::vector<long long> contact = pools.countWith(flags_, kNearLumen);
    std::vector<char> join(contact.size(), 0);
    std::vector<std::string> names(contact.size());
    int joined = 0;
    for (std::size_t c = 0; c < join.size(); ++c) {
        const double voxels = double(pools.components()[c].voxels);
        const FluidLevels::Level& level = levels[c];
        join[c] = voxelsToMl(voxels) >= o_.minFluidMl && level.areaMm2 >= o_.minLevelAreaMm2 &&
                  level.widthMm >= o_.minLevelWidthMm;
        joined += join[c];
        stats_.fluidRegionsWithoutLevel +=
            !join[c] && contact[c] > 0 && voxelsToMl(voxels) >= o_.minFluidMl;
        stats_.fluidVoxelsCleansed += join[c] ? pools.components()[c].voxels : 0;
        if (join[c])
            names[c] = "tagged fluid";
        else if (contact[c] > 0 && voxelsToMl(voxels) >= o_.minFluidMl)
            names[c] = "tagged fluid without an air-fluid level";
    }
    regions_->add(pools, names, join);
    if (stats_.fluidRegionsWithoutLevel)
        stats_.notes.push_back("left out " + std::to_string(stats_.fluidRegionsWithoutLevel) +
                               " tagged region(s) that touch the colon gas without an air-fluid "
                               "level (contrast beyond the wall, a catheter)");
    if (!joined)
        return;
    step(0.75);
    pools.paint(flags_, join, kScratch);
    LumenVolumeOps::dilateBit(flags_, g_, kScratch, kNearFluid, o_.rimVoxels, threads_);
    for (auto& f : flags_) {
        if (f & kScratch) {
            f |= kLumen;
        } else if ((f & kNearLumen) && (f & kNearFluid) && !(f & (kLumen | kOutside | kFluid))) {
            f |= kLumen;
            ++stats_.rimVoxels;
        }
        f &= std::uint8_t(~kScratch);
    }
    stats_.notes.push_back("electronic cleansing: " + std::to_string(joined) +
                           " tagged fluid pool(s) at air-fluid levels, " +
                           formatMl(voxelsToMl(double(stats_.fluidVoxelsCleansed))) +
                           ", joined the lumen with " + std::to_string(stats_.rimVoxels) +
                           " air-fluid rim voxels");
}

void Segmentation::fillHoles() {
    for (auto& f : flags_)
        f = (f & kLumen) ? kLumen : kScratch;
    LumenComponents background(flags_, g_, kScratch, true, true, threads_);
    const double maxVoxels = o_.maxHoleMl * 1000.0 / voxelMm3_;
    std::vector<char> fill(background.components().size(), 0);
    for (std::size_t c = 0; c < fill.size(); ++c) {
        const auto& comp = background.components()[c];
        const bool border =
            std::any_of(comp.touches.begin(), comp.touches.end(), [](bool t) { return t; });
        fill[c] = !border && comp.voxels <= maxVoxels;
        stats_.holeVoxelsFilled += fill[c] ? comp.voxels : 0;
    }
    background.paint(flags_, fill, kLumen);
}

vtkSmartPointer<vtkImageData> Segmentation::makeMask() {
    auto mask = vtkSmartPointer<vtkImageData>::New();
    mask->SetExtent(ct_->GetExtent());
    mask->SetSpacing(ct_->GetSpacing());
    mask->SetOrigin(ct_->GetOrigin());
    mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    auto* out = static_cast<std::uint8_t*>(mask->GetScalarPointer());
    std::vector<long long> counts(std::size_t(g_.nz), 0);
    LumenVolumeOps::parallelFor(g_.nz, threads_, [&](int k0, int k1) {
        for (int k = k0; k < k1; ++k)
            for (std::size_t v = g_.index(0, 0, k); v < g_.index(0, 0, k + 1); ++v) {
                out[v] = (flags_[v] & kLumen) ? 1 : 0;
                counts[k] += out[v];
            }
    });
    long long n = 0;
    for (long long c : counts)
        n += c;
    mask->GetPointData()->GetScalars()->SetName("lumen");
    stats_.lumenVoxels = n;
    return mask;
}

} // namespace

LumenSegmentation LumenSegmenter::segment(vtkImageData* ct, const std::array<double, 9>& axesLps,
                                          const Options& options, const Progress& progress) {
    Segmentation s(ct, axesLps, options, progress);
    return s.run();
}

} // namespace wvc
