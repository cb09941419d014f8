/// @file LumenSegmenter.cxx
/// @brief Gas threshold, body and lung removal, colon selection, electronic cleansing.

#include "wvc/study/LumenSegmenter.h"

#include "LumenComponents.h"
#include "LumenVolumeOps.h"

#include "wvc/core/Error.h"

#include <vtkDataArray.h>
#include <vtkImageCast.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

namespace wvc {

namespace {

// Bits of the per-voxel flag volume.
constexpr std::uint8_t kGas = 1, kOutside = 2, kLumen = 4, kFluid = 8, kNearLumen = 16,
                       kNearFluid = 32, kScratch = 64;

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
    void selectGas();
    std::vector<char> classifyGas(const LumenComponents& comps);
    std::vector<int> darkestQuartile(const LumenComponents& comps, const std::vector<char>& want);
    void growBoundary();
    void cleanse();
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
    double spacing_[3] = {1, 1, 1};
    double voxelMm3_ = 1.0;
    std::vector<std::int16_t> smooth_;
    std::vector<std::uint8_t> flags_;
    LumenStats stats_;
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
    : ct_(asShortImage(ct)), o_(o), progress_(p) {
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
    step(0.5);
    growBoundary();
    step(0.6);
    cleanse();
    step(0.85);
    fillHoles();
    step(0.95);
    vtkSmartPointer<vtkImageData> mask = makeMask();
    LumenSegmentation result{mask, stats_};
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

std::vector<int> Segmentation::darkestQuartile(const LumenComponents& comps,
                                               const std::vector<char>& want) {
    // Histogram of smoothed HU in 5 HU bins from -1100 to the gas threshold, wanted regions only.
    constexpr int kLow = -1100, kBin = 5;
    const int bins = std::max(1, int(o_.gasHu - kLow) / kBin + 1);
    const auto& cs = comps.components();
    std::vector<int> slot(cs.size(), -1);
    int big = 0;
    for (std::size_t c = 0; c < cs.size(); ++c)
        if (want[c])
            slot[c] = big++;
    std::vector<long long> hist(std::size_t(big) * bins, 0);
    for (std::size_t r = 0; r < comps.runs().size(); ++r) {
        const int s = slot[comps.componentOfRun(r)];
        if (s < 0)
            continue;
        const auto& run = comps.runs()[r];
        const std::int16_t* row = &smooth_[g_.index(0, run.j, run.k)];
        for (int i = run.i0; i < run.i1; ++i)
            ++hist[std::size_t(s) * bins + std::clamp((row[i] - kLow) / kBin, 0, bins - 1)];
    }
    std::vector<int> p25(cs.size(), kLow);
    for (std::size_t c = 0; c < cs.size(); ++c) {
        if (slot[c] < 0)
            continue;
        long long seen = 0;
        int b = 0;
        for (; b < bins && seen * 4 < cs[c].voxels; ++b)
            seen += hist[std::size_t(slot[c]) * bins + b];
        p25[c] = kLow + std::max(0, b - 1) * kBin;
    }
    return p25;
}

std::vector<char> Segmentation::classifyGas(const LumenComponents& comps) {
    const auto& cs = comps.components();
    // Lung candidates: big regions, and any region at the superior end (lung bases in a crop).
    std::vector<char> lung(cs.size(), 0);
    for (std::size_t c = 0; c < cs.size(); ++c)
        lung[c] = voxelsToMl(cs[c].voxels) >= o_.lungMinMl || cs[c].touches[superiorFace_];
    const std::vector<int> p25 = darkestQuartile(comps, lung);
    long long largest = 0;
    for (std::size_t c = 0; c < cs.size(); ++c) {
        lung[c] = lung[c] && p25[c] > o_.lungP25Hu;
        stats_.lungComponents += lung[c];
        if (!lung[c])
            largest = std::max(largest, cs[c].voxels);
    }
    std::vector<char> keep(cs.size(), 0);
    for (std::size_t c = 0; c < cs.size(); ++c) {
        if (lung[c] || voxelsToMl(cs[c].voxels) < o_.minComponentMl)
            continue;
        double diag2 = 0;
        for (int a = 0; a < 3; ++a)
            diag2 += std::pow((cs[c].hi[a] - cs[c].lo[a] + 1) * spacing_[a], 2);
        const double eqDiameter = std::cbrt(6.0 * cs[c].voxels * voxelMm3_ / M_PI);
        const double share = double(cs[c].voxels) / double(largest);
        const bool tube = std::sqrt(diag2) >= o_.minElongation * eqDiameter;
        keep[c] = share >= o_.keepFraction || (share >= o_.elongatedFraction && tube);
        stats_.componentsKept += keep[c];
    }
    std::ostringstream note;
    note << "kept " << stats_.componentsKept << " of " << cs.size()
         << " gas regions inside the body (largest " << formatMl(voxelsToMl(largest))
         << "; rule: >= " << o_.keepFraction * 100
         << "% of the largest, or >= " << o_.elongatedFraction * 100
         << "% and tube-like, and >= " << formatMl(o_.minComponentMl) << ")";
    stats_.notes.push_back(note.str());
    if (stats_.lungComponents)
        stats_.notes.push_back("dropped " + std::to_string(stats_.lungComponents) +
                               " lung region(s) (lung-like density)");
    return keep;
}

void Segmentation::selectGas() {
    LumenComponents comps(flags_, g_, kGas, true, true, threads_);
    stats_.gasComponents = int(comps.components().size());
    if (comps.components().empty())
        throw NoColonError("no colon found: no gas inside the body");
    step(0.4);
    const std::vector<char> keep = classifyGas(comps);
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

void Segmentation::cleanse() {
    const auto fluid = std::int16_t(std::clamp(o_.fluidHu, -32768.0, 32767.0));
    for (std::size_t v = 0; v < flags_.size(); ++v)
        if (smooth_[v] > fluid && !(flags_[v] & (kOutside | kLumen)))
            flags_[v] |= kFluid;
    LumenVolumeOps::dilateBit(flags_, g_, kLumen, kNearLumen, o_.rimVoxels, threads_);
    LumenComponents pools(flags_, g_, kFluid, true, true, threads_);
    const std::vector<long long> contact = pools.countWith(flags_, kNearLumen);
    std::vector<char> join(contact.size(), 0);
    int joined = 0;
    for (std::size_t c = 0; c < join.size(); ++c) {
        const double voxels = double(pools.components()[c].voxels);
        join[c] = voxelsToMl(voxels) >= o_.minFluidMl && contact[c] >= 4 &&
                  contact[c] >= o_.minFluidContact * voxels;
        joined += join[c];
        stats_.fluidVoxelsCleansed += join[c] ? pools.components()[c].voxels : 0;
    }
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
    stats_.notes.push_back(
        "electronic cleansing: " + std::to_string(joined) + " tagged fluid pool(s), " +
        formatMl(voxelsToMl(double(stats_.fluidVoxelsCleansed))) + ", joined the lumen with " +
        std::to_string(stats_.rimVoxels) + " air-fluid rim voxels");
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
