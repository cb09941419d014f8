/// @file test_wall_smoothing_render.cxx
/// @brief Issue 18's acceptance on the medium phantom (seed 1) prepared by the real programs:
/// its low-dose version (wvc-phantom --noise 60) and its thick-slice version (--slice-mm 2.5),
/// rendered over a 12-frame fly-through at 480x480 with the camera poses of the reference
/// study's centerline, against the reference: the noiseless thin-slice phantom of the same seed
/// (wvc-phantom --noise 0; each artefact phantom is it plus exactly its artefact).
/// Each preset's frames are compared with the reference's frames rendered with the same preset
/// (what the artefact changes in what the reader sees): the default wall smoothing must raise
/// that PSNR by at least 6 dB over the filter off. Polyps of 6 mm and more, seen with the
/// default preset, keep their silhouette area within 15 % of the reference's and their contrast
/// against the wall (at least 85 % of the reference's). The output also gives the same figures
/// for the filter off and what the default preset does to the reference's polyps.

#include "WallSmoothingProbe.h"

#include "wvc/study/StudyFolder.h"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

using namespace wvc;
using namespace wvc::test;
namespace fs = std::filesystem;

namespace {

constexpr int kSide = 480;
constexpr int kFrames = 12;
constexpr double kMinPsnrGainDb = 6.0;
constexpr double kAreaTolerance = 0.15;
constexpr double kMinContrastKept = 0.85;
constexpr double kMinPolypMm = 6.0;
constexpr int kMinSilhouettePixels = 200; ///< a polyp seen smaller is not judged

fs::path testData() {
    const char* bin = std::getenv("WVC_BIN_DIR");
    return fs::path(bin ? bin : ".").parent_path() / "test-data";
}

struct Polyp {
    glm::dvec3 centre;
    double radiusMm;
};

std::vector<Polyp> largePolyps() {
    std::ifstream in(testData() / "clean_reference" / "ct.truth.json");
    const nlohmann::json truth = nlohmann::json::parse(in);
    std::vector<Polyp> polyps;
    for (const auto& p : truth.at("polyps")) {
        const double d = p.at("diameter_mm").get<double>();
        const auto c = p.at("center_mm").get<std::array<double, 3>>();
        if (d >= kMinPolypMm)
            polyps.push_back({{c[0], c[1], c[2]}, 0.5 * d});
    }
    return polyps;
}

/// The reference camera poses: the fly-through, then one facing each polyp from the nearest
/// camera position of the reference path.
std::vector<CameraPose> referencePoses(const Study& reference, const std::vector<Polyp>& polyps) {
    EndoscopicScene scene(reference, EndoscopicScene::MapperKind::Wvc, WallSmoothingPreset::Off);
    const int count = int(reference.path.size());
    std::vector<CameraPose> poses;
    for (int f = 0; f < kFrames; ++f) {
        NavigationState s;
        s.cameraIndex = int((f + 0.5) * count / kFrames);
        poses.push_back(scene.pose(s));
    }
    for (const Polyp& p : polyps) {
        int nearest = 0;
        double best = 1e30;
        for (int i = 0; i < count; ++i) {
            const auto& q = reference.path[size_t(i)].xyzMm;
            const double d = glm::length(glm::dvec3(q[0], q[1], q[2]) - p.centre);
            if (d < best) {
                best = d;
                nearest = i;
            }
        }
        NavigationState s;
        s.cameraIndex = nearest;
        poses.push_back(scene.pose(scene.aimAt(s, nearest, p.centre)));
    }
    return poses;
}

std::vector<ProbeFrame> renderAll(const Study& study, WallSmoothingPreset preset,
                                  const std::vector<CameraPose>& poses) {
    EndoscopicScene scene(study, EndoscopicScene::MapperKind::Wvc, preset);
    SceneProbe probe(scene, kSide);
    std::vector<ProbeFrame> frames;
    for (const CameraPose& pose : poses)
        frames.push_back(probe.render(pose));
    return frames;
}

double meanPsnr(const std::vector<ProbeFrame>& a, const std::vector<ProbeFrame>& b) {
    double sum = 0.0;
    for (int f = 0; f < kFrames; ++f)
        sum += framePsnr(a[size_t(f)], b[size_t(f)]);
    return sum / kFrames;
}

class WallSmoothingRender : public ::testing::TestWithParam<const char*> {
protected:
    static void SetUpTestSuite() {
        for (const char* name : {"clean_reference-study", "low_dose-study", "thick_slice-study"})
            if (!StudyFolder::exists((testData() / name).string()))
                return;
        reference_ = new Study(StudyFolder::read((testData() / "clean_reference-study").string()));
        polyps_ = largePolyps();
        poses_ = referencePoses(*reference_, polyps_);
        referenceFrames_ = renderAll(*reference_, WallSmoothingPreset::Off, poses_);
        referenceStandardFrames_ = renderAll(*reference_, WallSmoothingPreset::Standard, poses_);
    }
    static void TearDownTestSuite() {
        delete reference_;
        reference_ = nullptr;
    }
    void SetUp() override {
        if (!reference_)
            GTEST_SKIP() << "the phantom study fixtures are missing";
    }
    static Study* reference_;
    static std::vector<Polyp> polyps_;
    static std::vector<CameraPose> poses_;
    static std::vector<ProbeFrame> referenceFrames_;
    static std::vector<ProbeFrame> referenceStandardFrames_;
};

Study* WallSmoothingRender::reference_ = nullptr;
std::vector<Polyp> WallSmoothingRender::polyps_;
std::vector<CameraPose> WallSmoothingRender::poses_;
std::vector<ProbeFrame> WallSmoothingRender::referenceFrames_;
std::vector<ProbeFrame> WallSmoothingRender::referenceStandardFrames_;

TEST_P(WallSmoothingRender, DefaultPresetRaisesPsnrAndKeepsPolyps) {
    const Study scan =
        StudyFolder::read((testData() / (std::string(GetParam()) + "-study")).string());
    const auto off = renderAll(scan, WallSmoothingPreset::Off, poses_);
    const auto standard = renderAll(scan, WallSmoothingPreset::Standard, poses_);
    // Each preset's frames against the reference rendered with the same preset: what the
    // artefact changes in what the reader sees.
    const double psnrOff = meanPsnr(off, referenceFrames_);
    const double psnrStandard = meanPsnr(standard, referenceStandardFrames_);
    std::cout << GetParam() << ": mean PSNR against the reference over " << kFrames
              << " frames: filter off " << psnrOff << " dB, standard " << psnrStandard
              << " dB (gain " << psnrStandard - psnrOff << " dB; against the reference rendered "
              << "off: standard " << meanPsnr(standard, referenceFrames_)
              << " dB; against the reference rendered standard: filter off "
              << meanPsnr(off, referenceStandardFrames_) << " dB)\n";
    EXPECT_GE(psnrStandard - psnrOff, kMinPsnrGainDb);
    if (const char* dump = std::getenv("WVC_WALL_SMOOTHING_DUMP")) // PNGs to look at
        for (size_t f = 0; f < poses_.size(); ++f) {
            const std::string stem = std::string(dump) + "/" + std::to_string(f) + "_";
            writeFramePng(stem + "reference.png", referenceFrames_[f]);
            writeFramePng(stem + GetParam() + "_off.png", off[f]);
            writeFramePng(stem + GetParam() + "_standard.png", standard[f]);
        }
    int judged = 0;
    for (size_t p = 0; p < polyps_.size(); ++p) {
        const size_t f = size_t(kFrames) + p;
        const glm::dvec3 c = polyps_[p].centre;
        const double r = polyps_[p].radiusMm;
        const auto refMask = polypSilhouette(referenceStandardFrames_[f], c, r);
        const int refArea = countOf(refMask);
        if (refArea < kMinSilhouettePixels)
            continue;
        ++judged;
        const double ratio = double(countOf(polypSilhouette(standard[f], c, r))) / refArea;
        const double refContrast = polypContrast(referenceStandardFrames_[f], refMask);
        const double contrast = polypContrast(standard[f], refMask);
        const auto trueMask = polypSilhouette(referenceFrames_[f], c, r);
        std::cout << "  polyp " << p << " (" << 2 * r << " mm): silhouette " << refArea
                  << " px, standard/reference " << ratio << ", contrast " << contrast << " vs "
                  << refContrast << " grey levels; filter off: silhouette "
                  << double(countOf(polypSilhouette(off[f], c, r))) / countOf(trueMask)
                  << " of the reference's, contrast " << polypContrast(off[f], trueMask) << " vs "
                  << polypContrast(referenceFrames_[f], trueMask)
                  << "; the standard preset on the reference: silhouette "
                  << double(refArea) / countOf(trueMask) << " of the filter off's\n";
        EXPECT_NEAR(ratio, 1.0, kAreaTolerance) << "polyp " << p;
        EXPECT_GE(contrast, kMinContrastKept * refContrast) << "polyp " << p;
    }
    EXPECT_GT(judged, 0) << "no polyp of 6 mm or more was seen";
}

INSTANTIATE_TEST_SUITE_P(Artefacts, WallSmoothingRender,
                         ::testing::Values("low_dose", "thick_slice"));

} // namespace
