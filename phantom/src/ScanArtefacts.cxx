#include "ScanArtefacts.h"

#include "VolumeFilters.h"

#include "wvc/core/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace wvc {

namespace {

constexpr double kNoiseCorrelationVoxels = 0.6; ///< sigma of the smoothing of white noise
constexpr double kWhiteNoiseHu = 300.0;         ///< before smoothing (clamping stays rare)
constexpr double kFwhmPerSigma = 2.3548200450309493;
constexpr double kMinProfileSigma = 0.25; ///< thin slices, at the least (no aliasing)

VolumeGrid gridOf(vtkImageData* image) {
    int d[3];
    double s[3], o[3];
    image->GetDimensions(d);
    image->GetSpacing(s);
    image->GetOrigin(o);
    return VolumeGrid{d[0], d[1], d[2], Vec3(s[0], s[1], s[2]), Vec3(o[0], o[1], o[2])};
}

/// Weights of the thin slices (spacing `thinMm`, `count` of them) in the thick slice centred
/// `centreMm` above the first: a Gaussian of `sigma` mm integrated against the linear
/// interpolation between thin slices.
std::vector<double> sliceWeights(double centreMm, double sigma, double thinMm, int count) {
    std::vector<double> w(std::size_t(count), 0.0);
    const double step = thinMm / 20.0;
    for (double z = centreMm - 3.0 * sigma; z <= centreMm + 3.0 * sigma; z += step) {
        const double g = std::exp(-0.5 * (z - centreMm) * (z - centreMm) / (sigma * sigma));
        const double kf = std::clamp(z / thinMm, 0.0, double(count - 1));
        const int k0 = std::min(int(kf), count - 1);
        const double frac = kf - k0;
        w[std::size_t(k0)] += g * (1.0 - frac);
        if (k0 + 1 < count)
            w[std::size_t(k0) + 1] += g * frac;
    }
    double sum = 0;
    for (double v : w)
        sum += v;
    for (double& v : w)
        v /= sum;
    return w;
}

vtkSmartPointer<vtkImageData> newLike(vtkImageData* thin, int nz, double sliceMm, int type) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    int d[3];
    thin->GetDimensions(d);
    const double* s = thin->GetSpacing();
    image->SetDimensions(d[0], d[1], nz);
    image->SetSpacing(s[0], s[1], sliceMm);
    image->SetOrigin(thin->GetOrigin());
    image->AllocateScalars(type, 1);
    return image;
}

/// Each thick slice of `thin` (int16 or uint8): the weighted sum of the thin slices, rounded
/// (int16) or thresholded at one half (uint8 0/1 masks).
template <class T>
vtkSmartPointer<vtkImageData> resampleSlices(vtkImageData* thin, int nz, double sliceMm,
                                             double sigmaMm, int type) {
    auto thick = newLike(thin, nz, sliceMm, type);
    const VolumeGrid g = gridOf(thin);
    const T* in = static_cast<const T*>(thin->GetScalarPointer());
    T* out = static_cast<T*>(thick->GetScalarPointer());
    std::vector<double> acc(g.sliceSize());
    for (int m = 0; m < nz; ++m) {
        const std::vector<double> w = sliceWeights(m * sliceMm, sigmaMm, g.spacing.z, g.nz);
        std::fill(acc.begin(), acc.end(), 0.0);
        for (int k = 0; k < g.nz; ++k) {
            if (w[std::size_t(k)] < 1e-6)
                continue;
            const T* slice = in + std::size_t(k) * g.sliceSize();
            for (std::size_t v = 0; v < acc.size(); ++v)
                acc[v] += w[std::size_t(k)] * slice[v];
        }
        T* dst = out + std::size_t(m) * g.sliceSize();
        for (std::size_t v = 0; v < acc.size(); ++v)
            dst[v] = type == VTK_UNSIGNED_CHAR ? T(acc[v] >= 0.5) : T(std::lround(acc[v]));
    }
    return thick;
}

/// Distractor labels: the nearest thin slice of each thick one.
vtkSmartPointer<vtkImageData> nearestSlices(vtkImageData* thin, int nz, double sliceMm) {
    auto thick = newLike(thin, nz, sliceMm, VTK_UNSIGNED_CHAR);
    const VolumeGrid g = gridOf(thin);
    const auto* in = static_cast<const std::uint8_t*>(thin->GetScalarPointer());
    auto* out = static_cast<std::uint8_t*>(thick->GetScalarPointer());
    for (int m = 0; m < nz; ++m) {
        const int k = std::clamp(int(std::lround(m * sliceMm / g.spacing.z)), 0, g.nz - 1);
        std::memcpy(out + std::size_t(m) * g.sliceSize(), in + std::size_t(k) * g.sliceSize(),
                    g.sliceSize());
    }
    return thick;
}

void retruth(PhantomTruth& t, int nz, double sliceMm) {
    t.dims[2] = nz;
    t.spacingMm[2] = sliceMm;
    for (std::size_t i = 0; i < t.centerlineMm.size() && i < t.centerlineIjk.size(); ++i)
        t.centerlineIjk[i][2] = (t.centerlineMm[i][2] - t.originMm[2]) / sliceMm;
    for (PhantomPolyp& p : t.polyps)
        p.centerIjk[2] = (p.centerMm[2] - t.originMm[2]) / sliceMm;
    const auto* lumen = static_cast<const std::uint8_t*>(t.trueLumen->GetScalarPointer());
    t.lumenVoxels = std::count(lumen, lumen + t.trueLumen->GetNumberOfPoints(), std::uint8_t(1));
}

} // namespace

void ScanArtefacts::thickSlices(Phantom& phantom, double sliceMm, double thinSigmaMm) {
    const VolumeGrid g = gridOf(phantom.ct);
    if (sliceMm < g.spacing.z - 1e-9) {
        char spacing[32];
        std::snprintf(spacing, sizeof spacing, "%g", g.spacing.z);
        throw InputError(std::string("--slice-mm must be at least the phantom's slice spacing (") +
                         spacing + " mm)");
    }
    const int nz = int(std::floor((g.nz - 1) * g.spacing.z / sliceMm + 1e-9)) + 1;
    // The thin volume is already blurred along z (thinSigmaMm); the added profile brings the
    // whole slice profile to a full width at half maximum of sliceMm.
    const double wanted = sliceMm / kFwhmPerSigma;
    const double sigma = std::sqrt(std::max(wanted * wanted - thinSigmaMm * thinSigmaMm,
                                            std::pow(kMinProfileSigma * g.spacing.z, 2.0)));
    phantom.ct = resampleSlices<std::int16_t>(phantom.ct, nz, sliceMm, sigma, VTK_SHORT);
    PhantomTruth& t = phantom.truth;
    t.trueLumen = resampleSlices<std::uint8_t>(t.trueLumen, nz, sliceMm, sigma, VTK_UNSIGNED_CHAR);
    if (t.distractors)
        t.distractors = nearestSlices(t.distractors, nz, sliceMm);
    retruth(t, nz, sliceMm);
}

void ScanArtefacts::correlatedNoise(vtkImageData* ct, double sigmaHu, std::uint32_t seed) {
    const VolumeGrid g = gridOf(ct);
    std::vector<std::int16_t> noise(g.voxelCount(), 0);
    VolumeFilters::addNoise(noise.data(), noise.size(), kWhiteNoiseHu, seed);
    const double s = kNoiseCorrelationVoxels;
    VolumeFilters::gaussianBlur(noise.data(), g, Vec3(s, s, s));
    double sum = 0, sumSq = 0;
    for (std::int16_t v : noise) {
        sum += v;
        sumSq += double(v) * v;
    }
    const double n = double(noise.size());
    const double mean = sum / n;
    const double deviation = std::sqrt(std::max(1e-12, sumSq / n - mean * mean));
    const double scale = sigmaHu / deviation;
    auto* hu = static_cast<std::int16_t*>(ct->GetScalarPointer());
    for (std::size_t v = 0; v < noise.size(); ++v) {
        const double value = hu[v] + (noise[v] - mean) * scale;
        hu[v] = std::int16_t(std::lround(std::clamp(value, -1024.0, 3071.0)));
    }
}

void ScanArtefacts::quantize(vtkImageData* ct, double stepHu) {
    auto* hu = static_cast<std::int16_t*>(ct->GetScalarPointer());
    const vtkIdType n = ct->GetNumberOfPoints();
    for (vtkIdType v = 0; v < n; ++v) {
        const double level = std::round((hu[v] + 1024.0) / stepHu);
        hu[v] = std::int16_t(std::min(3071.0, -1024.0 + level * stepHu));
    }
}

void ScanArtefacts::apply(Phantom& phantom, const PhantomScanArtefacts& a, std::uint32_t seed,
                          double thinSigmaMm) {
    if (a.sliceMm > 0)
        thickSlices(phantom, a.sliceMm, thinSigmaMm);
    if (a.noiseHu > 0)
        correlatedNoise(phantom.ct, a.noiseHu, seed * 2654435761u + 7919u);
    if (a.quantizeHu > 0)
        quantize(phantom.ct, a.quantizeHu);
    phantom.truth.artefacts = a;
}

} // namespace wvc
