/// @file test_prepare_accuracy.cxx
/// @brief Preparation scored against ground truth: the medium phantom through wvc-prepare
/// (lumen Dice, centerline distance, coverage, rectum first), and the gas kept in a real
/// abdominal CT against its TotalSegmentator colon label.

#include "PrepareTestSupport.h"

#include "wvc/core/Error.h"
#include "wvc/phantom/Phantom.h"
#include "wvc/study/LumenSegmenter.h"
#include "wvc/study/StudyFolder.h"
#include "wvc/study/VolumeReader.h"

#include <gtest/gtest.h>
#include <vtkNIFTIImageReader.h>

#include <cmath>
#include <fstream>

using namespace wvc::test;

namespace {

double dist(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
}

/// Index of the truth sample nearest to p, and its distance.
std::pair<std::size_t, double> nearest(const std::vector<std::array<double, 3>>& line,
                                       const std::array<double, 3>& p) {
    std::pair<std::size_t, double> best{0, 1e300};
    for (std::size_t n = 0; n < line.size(); ++n) {
        const double d = dist(line[n], p);
        if (d < best.second)
            best = {n, d};
    }
    return best;
}

double dice(vtkImageData* a, vtkImageData* b) {
    const auto* pa = static_cast<const unsigned char*>(a->GetScalarPointer());
    const auto* pb = static_cast<const unsigned char*>(b->GetScalarPointer());
    long long na = 0, nb = 0, both = 0;
    for (vtkIdType v = 0; v < a->GetNumberOfPoints(); ++v) {
        na += pa[v] != 0;
        nb += pb[v] != 0;
        both += pa[v] && pb[v];
    }
    return 2.0 * both / double(na + nb);
}

} // namespace

TEST(PrepareAccuracy, MediumPhantomLumenAndCenterline) {
    const std::string bin = envOr("WVC_BIN_DIR");
    if (bin.empty() || !std::ifstream(bin + "/wvc-prepare") || !std::ifstream(bin + "/wvc-phantom"))
        GTEST_SKIP() << "WVC_BIN_DIR/wvc-prepare or wvc-phantom not built";
    const std::string dir = makeScratchDir("medium");
    const std::string ct = dir + "/medium.nii.gz";
    ProcessResult r = runProcess({bin + "/wvc-phantom", "-o", ct, "--size", "medium"}, 120);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runProcess({bin + "/wvc-prepare", ct, "-o", dir + "/study"}, 120);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const wvc::Study study = wvc::StudyFolder::read(dir + "/study");
    const wvc::PhantomTruth truth = wvc::readPhantomTruth(wvc::phantomTruthPath(ct));
    ASSERT_TRUE(truth.trueLumen);
    ASSERT_EQ(study.info.dims, truth.dims);

    const double d = dice(study.lumen, truth.trueLumen);
    EXPECT_GE(d, 0.95) << "lumen Dice against the true lumen (tagged fluid included)";

    ASSERT_GE(study.path.size(), 10u);
    double sum = 0, worst = 0;
    for (const auto& p : study.path) {
        const double e = nearest(truth.centerlineMm, p.xyzMm).second;
        sum += e;
        worst = std::max(worst, e);
    }
    const double mean = sum / study.path.size();
    EXPECT_LE(mean, 1.5) << "mean distance to the true centerline (mm)";
    EXPECT_LE(worst, 5.0) << "max distance to the true centerline (mm)";
    // Coverage: true samples with a camera within 5 mm, weighted by the true arc length.
    double covered = 0, total = 0;
    for (std::size_t n = 1; n < truth.centerlineMm.size(); ++n) {
        const double step = dist(truth.centerlineMm[n], truth.centerlineMm[n - 1]);
        total += step;
        double best = 1e300;
        for (const auto& p : study.path)
            best = std::min(best, dist(p.xyzMm, truth.centerlineMm[n]));
        covered += best <= 5.0 ? step : 0.0;
    }
    EXPECT_GE(covered / total, 0.95) << "fraction of the true length covered";
    const std::size_t n = truth.centerlineMm.size();
    EXPECT_LT(nearest(truth.centerlineMm, study.path.front().xyzMm).first, n / 20)
        << "rectum first";
    EXPECT_GT(nearest(truth.centerlineMm, study.path.back().xyzMm).first, n - n / 20)
        << "cecum last";
    std::cout << "medium phantom: Dice " << d << ", centerline mean " << mean << " mm, max "
              << worst << " mm, coverage " << covered / total << "\n";
}

namespace {

vtkSmartPointer<vtkImageData> readLabel(const std::string& path) {
    auto reader = vtkSmartPointer<vtkNIFTIImageReader>::New();
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkSmartPointer<vtkImageData> label = reader->GetOutput();
    return label;
}

/// Label voxels (non-zero) grown by `r` voxels (Chebyshev), as 0/1 bytes.
std::vector<unsigned char> dilated(vtkImageData* label, int r) {
    int d[3];
    label->GetDimensions(d);
    std::vector<unsigned char> out(std::size_t(d[0]) * d[1] * d[2], 0);
    for (int k = 0; k < d[2]; ++k)
        for (int j = 0; j < d[1]; ++j)
            for (int i = 0; i < d[0]; ++i) {
                if (label->GetScalarComponentAsDouble(i, j, k, 0) == 0)
                    continue;
                for (int c = std::max(0, k - r); c <= std::min(d[2] - 1, k + r); ++c)
                    for (int b = std::max(0, j - r); b <= std::min(d[1] - 1, j + r); ++b)
                        for (int a = std::max(0, i - r); a <= std::min(d[0] - 1, i + r); ++a)
                            out[(std::size_t(c) * d[1] + b) * d[0] + a] = 1;
            }
    return out;
}

} // namespace

TEST(PrepareAccuracy, GasKeptInARealAbdomenLiesInsideItsColonLabel) {
    const std::string data = envOr("WVC_SHARED_DATA") + "/abdomen-ct";
    if (!std::ifstream(data + "/example_ct_sm.nii.gz"))
        GTEST_SKIP() << "shared data missing: " << data;
    const wvc::LoadedVolume scan = wvc::readCtVolume(data + "/example_ct_sm.nii.gz");
    const auto seg = wvc::LumenSegmenter::segment(scan.ct, scan.axesLps);
    vtkSmartPointer<vtkImageData> colon = readLabel(data + "/seg/example_seg_fast_colon.nii.gz");
    vtkSmartPointer<vtkImageData> bowel =
        readLabel(data + "/seg/example_seg_fast_small_bowel.nii.gz");
    int d[3], dl[3];
    scan.ct->GetDimensions(d);
    colon->GetDimensions(dl);
    ASSERT_EQ(std::vector<int>(d, d + 3), std::vector<int>(dl, dl + 3));
    // Kept gas: lumen voxels darker than -700 HU (not the cleansed fluid or the wall edge).
    // TotalSegmentator's "fast" labels are on the same 3 mm grid, so a kept gas voxel one
    // voxel outside the label is a boundary disagreement, not a wrong region: allow 1 voxel.
    const auto* lumen = static_cast<const unsigned char*>(seg.lumen->GetScalarPointer());
    const auto* hu = static_cast<const short*>(scan.ct->GetScalarPointer());
    const auto colonNear = dilated(colon, 1), colonExact = dilated(colon, 0);
    const auto bowelExact = dilated(bowel, 0);
    long long kept = 0, keptNearColon = 0, keptInBowel = 0, colonGas = 0, colonGasKept = 0;
    for (std::size_t v = 0; v < colonNear.size(); ++v) {
        const bool gas = hu[v] < -700;
        colonGas += gas && colonExact[v];
        colonGasKept += gas && colonExact[v] && lumen[v];
        if (!lumen[v] || !gas)
            continue;
        ++kept;
        keptNearColon += colonNear[v];
        keptInBowel += bowelExact[v];
    }
    std::cout << "example_ct_sm: kept gas " << kept << " voxels, " << keptNearColon
              << " within 1 voxel of the colon label, " << keptInBowel << " in small bowel; "
              << colonGasKept << " of the label's " << colonGas << " gas voxels kept\n";
    ASSERT_GT(colonGas, 1000) << "the crop holds colon gas";
    ASSERT_GT(kept, 0);
    EXPECT_GE(double(keptNearColon) / kept, 0.95) << "kept gas lies in the colon";
    EXPECT_LE(double(keptInBowel) / kept, 0.02) << "small-bowel gas left out";
    EXPECT_GE(double(colonGasKept) / colonGas, 0.8) << "most colon gas found";
}
