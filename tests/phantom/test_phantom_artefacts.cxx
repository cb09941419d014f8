/// @file test_phantom_artefacts.cxx
/// @brief The scan artefacts of the synthetic phantom (PhantomScanArtefacts: --noise,
/// --slice-mm, --quantize): each keeps the anatomy, geometry and centerline of the same seed
/// without it (the noiseless thin-slice reference) and does what it says to the CT.

#include "PhantomTestUtil.h"

#include "wvc/core/Error.h"
#include "wvc/phantom/Phantom.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace wvc;

namespace {

PhantomOptions small(const PhantomScanArtefacts& artefacts = {}) {
    PhantomOptions o;
    o.size = PhantomSize::Small;
    o.seed = 3;
    o.artefacts = artefacts;
    return o;
}

const Phantom& reference() {
    static const Phantom p = generatePhantom(small());
    return p;
}

const std::int16_t* voxels(const Phantom& p) {
    return static_cast<const std::int16_t*>(p.ct->GetScalarPointer());
}

void expectSameAnatomy(const PhantomTruth& a, const PhantomTruth& b) {
    EXPECT_EQ(a.originMm, b.originMm);
    EXPECT_EQ(a.centerlineMm, b.centerlineMm);
    EXPECT_EQ(a.radiiMm, b.radiiMm);
    ASSERT_EQ(a.polyps.size(), b.polyps.size());
    for (size_t i = 0; i < a.polyps.size(); ++i)
        EXPECT_EQ(a.polyps[i].centerMm, b.polyps[i].centerMm);
}

} // namespace

TEST(PhantomArtefacts, NoiseIsCorrelatedAndHasTheAskedDeviation) {
    PhantomScanArtefacts a;
    a.noiseHu = 60;
    const Phantom noisy = generatePhantom(small(a));
    expectSameAnatomy(noisy.truth, reference().truth);
    EXPECT_EQ(noisy.truth.dims, reference().truth.dims);
    EXPECT_EQ(noisy.truth.artefacts.noiseHu, 60);
    const auto* n = voxels(noisy);
    const auto* r = voxels(reference());
    const int nx = noisy.truth.dims[0];
    double sum = 0, sumSq = 0, lagged = 0;
    long count = 0;
    for (vtkIdType v = 0; v + 1 < noisy.ct->GetNumberOfPoints(); ++v) {
        if (r[v] < -800 || r[v + 1] < -800 || (v + 1) % nx == 0)
            continue; // clamping at -1024 HU bends the noise in air
        const double d = n[v] - r[v], next = n[v + 1] - r[v + 1];
        sum += d;
        sumSq += d * d;
        lagged += d * next;
        ++count;
    }
    const double mean = sum / count, var = sumSq / count - mean * mean;
    EXPECT_NEAR(std::sqrt(var), 60.0, 3.0);
    EXPECT_NEAR(mean, 0.0, 2.0);
    EXPECT_GT((lagged / count - mean * mean) / var, 0.2) << "neighbours' noise is correlated";
}

TEST(PhantomArtefacts, ThickSlicesKeepTheGeometryOnACoarserZGrid) {
    PhantomScanArtefacts a;
    a.sliceMm = 8.0;
    const Phantom thick = generatePhantom(small(a));
    const PhantomTruth& t = thick.truth;
    expectSameAnatomy(t, reference().truth);
    EXPECT_EQ(t.dims[0], reference().truth.dims[0]);
    EXPECT_EQ(t.dims[2], 45); // 89 gaps of 4 mm = 356 mm, one slice every 8 mm
    EXPECT_DOUBLE_EQ(t.spacingMm[2], 8.0);
    int dims[3];
    thick.ct->GetDimensions(dims);
    EXPECT_EQ(dims[2], 45);
    EXPECT_DOUBLE_EQ(thick.ct->GetSpacing()[2], 8.0);
    EXPECT_DOUBLE_EQ(thick.ct->GetOrigin()[2], reference().ct->GetOrigin()[2]);
    t.trueLumen->GetDimensions(dims);
    EXPECT_EQ(dims[2], 45);
    for (size_t i = 0; i < t.centerlineIjk.size(); i += 97)
        EXPECT_NEAR(t.centerlineIjk[i][2], (t.centerlineMm[i][2] - t.originMm[2]) / 8.0, 1e-9);
    // Slice m lies where thin slice 2m lies: away from edges the two agree on average.
    const size_t nxy = size_t(t.dims[0]) * t.dims[1];
    double diff = 0;
    for (size_t v = 0; v < nxy; ++v)
        diff += std::abs(voxels(thick)[20 * nxy + v] - voxels(reference())[40 * nxy + v]);
    EXPECT_LT(diff / nxy, 60.0);
    EXPECT_GT(t.lumenVoxels, reference().truth.lumenVoxels / 3); // about half: half the slices
    EXPECT_LT(t.lumenVoxels, reference().truth.lumenVoxels);
}

TEST(PhantomArtefacts, ThinnerSlicesThanTheGridAreRefused) {
    PhantomScanArtefacts a;
    a.sliceMm = 2.0;
    EXPECT_THROW(generatePhantom(small(a)), InputError);
}

TEST(PhantomArtefacts, QuantizationLeavesOnlyMultiplesOfTheStep) {
    PhantomScanArtefacts a;
    a.quantizeHu = 16;
    const Phantom q = generatePhantom(small(a));
    expectSameAnatomy(q.truth, reference().truth);
    const auto* v = voxels(q);
    const auto* r = voxels(reference());
    for (vtkIdType i = 0; i < q.ct->GetNumberOfPoints(); ++i) {
        ASSERT_TRUE((v[i] + 1024) % 16 == 0 || v[i] == 3071) << v[i];
        ASSERT_LE(std::abs(v[i] - r[i]), 8);
    }
}

TEST(PhantomArtefacts, TheTruthFileRecordsThem) {
    PhantomScanArtefacts a;
    a.noiseHu = 30;
    a.quantizeHu = 4;
    const Phantom p = generatePhantom(small(a));
    const std::string dir = wvc::test::scratchDir("phantom-artefacts");
    writePhantom(p, dir + "/ct.nii.gz");
    const PhantomTruth back = readPhantomTruth(phantomTruthPath(dir + "/ct.nii.gz"));
    EXPECT_EQ(back.artefacts.noiseHu, 30);
    EXPECT_EQ(back.artefacts.quantizeHu, 4);
    EXPECT_EQ(back.artefacts.sliceMm, 0);
    EXPECT_FALSE(back.artefacts.noiseless);
    PhantomScanArtefacts clean;
    clean.noiseless = true; // wvc-phantom --noise 0
    writePhantom(generatePhantom(small(clean)), dir + "/clean.nii.gz");
    EXPECT_TRUE(readPhantomTruth(phantomTruthPath(dir + "/clean.nii.gz")).artefacts.noiseless);
}

TEST(PhantomArtefacts, TheNoiselessReferenceIsThePhantomWithoutItsWhiteNoise) {
    // The reference of the artefacts (wvc-phantom --noise 0): the same anatomy with none of
    // the 18 HU white noise every other phantom has, so that an artefact phantom is its
    // reference plus exactly the artefacts asked for.
    PhantomScanArtefacts clean;
    clean.noiseless = true;
    const Phantom noiseless = generatePhantom(small(clean));
    expectSameAnatomy(noiseless.truth, reference().truth);
    const auto* c = voxels(noiseless);
    const auto* r = voxels(reference());
    double sum = 0, sumSq = 0;
    long count = 0;
    for (vtkIdType v = 0; v < noiseless.ct->GetNumberOfPoints(); ++v) {
        if (c[v] < -950)
            continue; // clamping at -1024 HU bends the noise in air
        const double d = r[v] - c[v];
        sum += d;
        sumSq += d * d;
        ++count;
    }
    const double mean = sum / count;
    EXPECT_NEAR(std::sqrt(sumSq / count - mean * mean), 18.0, 1.5);
    PhantomScanArtefacts low = clean;
    low.noiseHu = 60;
    const Phantom lowDose = generatePhantom(small(low));
    const auto* n = voxels(lowDose);
    sum = sumSq = 0;
    count = 0;
    for (vtkIdType v = 0; v < noiseless.ct->GetNumberOfPoints(); ++v) {
        if (c[v] < -800)
            continue;
        const double d = n[v] - c[v];
        sum += d;
        sumSq += d * d;
        ++count;
    }
    EXPECT_NEAR(std::sqrt(sumSq / count - (sum / count) * (sum / count)), 60.0, 3.0);
}
