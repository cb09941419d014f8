/// @file test_prepare_hard_cases.cxx
/// @brief The hard cases of real anatomy through the real wvc-prepare, scored against the
/// phantom's ground truth: each `wvc-phantom` hard-case option alone and all combined (path
/// within 5 mm of the true path, mean distance, rectum first, lumen Dice with the submerged
/// segment counted as lumen, path outside the lumen, distractors kept out), the notes in
/// study.json, and the real colon model voxelized at 1.6 mm against its expert path.

#include "PrepareTestSupport.h"

#include "wvc/phantom/Phantom.h"
#include "wvc/phantom/PhantomScore.h"
#include "wvc/study/StudyFolder.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

using namespace wvc::test;

namespace {

/// Acceptance of issue 12, the same for every case.
constexpr double kMinCoverage = 0.95;
constexpr double kMaxMeanMm = 2.0;
constexpr double kMinDice = 0.95;
constexpr double kMaxOutsideMm = 10.0;

struct Prepared {
    wvc::Study study;
    wvc::PhantomTruth truth;
    nlohmann::json json;
};

std::string binDir() {
    return envOr("WVC_BIN_DIR");
}

bool programsBuilt() {
    return std::ifstream(binDir() + "/wvc-prepare").good() &&
           std::ifstream(binDir() + "/wvc-phantom").good();
}

/// wvc-phantom (medium, seed 1, the given flags) then wvc-prepare, read back.
Prepared prepareCase(const std::string& tag, const std::vector<std::string>& flags) {
    const std::string dir = makeScratchDir("hard_" + tag);
    const std::string ct = dir + "/ct.nii.gz";
    std::vector<std::string> phantom = {
        binDir() + "/wvc-phantom", "-o", ct, "--size", "medium", "--seed", "1"};
    phantom.insert(phantom.end(), flags.begin(), flags.end());
    ProcessResult r = runProcess(phantom, 120);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    r = runProcess({binDir() + "/wvc-prepare", ct, "-o", dir + "/study"}, 240);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    Prepared p;
    p.study = wvc::StudyFolder::read(dir + "/study");
    p.truth = wvc::readPhantomTruth(wvc::phantomTruthPath(ct));
    p.json = nlohmann::json::parse(readText(dir + "/study/study.json"));
    return p;
}

std::vector<wvc::ScorePoint> pathOf(const wvc::Study& study) {
    std::vector<wvc::ScorePoint> path;
    for (const wvc::CenterlinePoint& p : study.path)
        path.push_back(p.xyzMm);
    return path;
}

bool anyNoteHas(const nlohmann::json& json, const std::string& words) {
    for (const auto& note : json.at("notes"))
        if (note.get<std::string>().find(words) != std::string::npos)
            return true;
    return false;
}

/// Every acceptance point of one case.
void expectAccepted(const std::string& tag, const std::vector<std::string>& flags) {
    const Prepared p = prepareCase(tag, flags);
    ASSERT_GE(p.study.path.size(), 10u);
    const wvc::PhantomScoreCard c =
        wvc::PhantomScore::score(p.truth, pathOf(p.study), p.study.lumen);
    std::cout << tag << ": coverage " << c.pathCoverage << ", mean " << c.meanDistanceMm
              << " mm, Dice " << c.lumenDice << ", outside " << c.outsideLumenMm << " mm, stomach "
              << c.stomachVoxels << ", contrast " << c.contrastVoxels << ", path_lumen_coverage "
              << p.json.value("path_lumen_coverage", -1.0) << "\n";
    EXPECT_GE(c.pathCoverage, kMinCoverage) << tag << ": true path within 5 mm of ours";
    EXPECT_LE(c.meanDistanceMm, kMaxMeanMm) << tag << ": mean distance to the true path";
    EXPECT_TRUE(c.rectumFirst) << tag << ": starts " << c.startToRectumMm << " mm from the rectum, "
                               << c.startToCecumMm << " mm from the cecum";
    EXPECT_GE(c.lumenDice, kMinDice) << tag << ": lumen Dice (submerged fluid counted)";
    EXPECT_LE(c.outsideLumenMm, kMaxOutsideMm) << tag << ": path outside a continuous lumen";
    EXPECT_EQ(c.stomachVoxels, 0) << tag << ": stomach voxels in the lumen";
    EXPECT_EQ(c.contrastVoxels, 0) << tag << ": small-bowel contrast voxels in the lumen";
    // study.json tells what was decided: the coverage, how each end was chosen.
    ASSERT_TRUE(p.json.contains("path_lumen_coverage")) << tag;
    EXPECT_GT(p.json.at("path_lumen_coverage").get<double>(), 0.5) << tag;
    EXPECT_TRUE(anyNoteHas(p.json, "rectum")) << tag << ": a note on the rectum end";
    EXPECT_TRUE(anyNoteHas(p.json, "cecum")) << tag << ": a note on the cecum end";
}

} // namespace

TEST(PrepareHardCases, SubmergedSegment) {
    if (!programsBuilt())
        GTEST_SKIP() << "wvc-prepare or wvc-phantom not built";
    expectAccepted("submerged", {"--submerged"});
}

TEST(PrepareHardCases, KissingLoops) {
    if (!programsBuilt())
        GTEST_SKIP() << "wvc-prepare or wvc-phantom not built";
    expectAccepted("kissing", {"--kissing"});
}

TEST(PrepareHardCases, StomachBubble) {
    if (!programsBuilt())
        GTEST_SKIP() << "wvc-prepare or wvc-phantom not built";
    expectAccepted("stomach", {"--stomach"});
}

TEST(PrepareHardCases, OralContrastInSmallBowel) {
    if (!programsBuilt())
        GTEST_SKIP() << "wvc-prepare or wvc-phantom not built";
    expectAccepted("oral_contrast", {"--oral-contrast"});
}

TEST(PrepareHardCases, CollapsedSegment) {
    if (!programsBuilt())
        GTEST_SKIP() << "wvc-prepare or wvc-phantom not built";
    expectAccepted("collapsed", {"--collapsed"});
}

TEST(PrepareHardCases, TangledSigmoid) {
    if (!programsBuilt())
        GTEST_SKIP() << "wvc-prepare or wvc-phantom not built";
    expectAccepted("tangled", {"--tangled-sigmoid"});
}

TEST(PrepareHardCases, RectalTubeAndTable) {
    if (!programsBuilt())
        GTEST_SKIP() << "wvc-prepare or wvc-phantom not built";
    expectAccepted("tube_table", {"--rectal-tube", "--table"});
}

TEST(PrepareHardCases, AllCombined) {
    if (!programsBuilt())
        GTEST_SKIP() << "wvc-prepare or wvc-phantom not built";
    expectAccepted("all", {"--hard-cases"});
}

TEST(PrepareHardCases, RealColonModelAtCoarseGrid) {
    const std::string model = envOr("WVC_SHARED_DATA") + "/colon-model";
    if (!programsBuilt() || !std::ifstream(model + "/large_intestine_20k.vtk"))
        GTEST_SKIP() << "programs or shared colon model missing";
    // 1.6 mm: the coarse grid where touching loops merge (0.8 mm is over 256^3: wvc-bench).
    const std::string dir = makeScratchDir("hard_colon_model");
    const std::string ct = dir + "/model.nii.gz";
    ProcessResult r = runProcess({binDir() + "/wvc-phantom", "--colon-model",
                                  model + "/large_intestine_20k.vtk", "--spacing", "1.6", "-o", ct},
                                 180);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runProcess({binDir() + "/wvc-prepare", ct, "-o", dir + "/study"}, 240);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const wvc::Study study = wvc::StudyFolder::read(dir + "/study");
    const std::vector<wvc::ScorePoint> expert =
        wvc::readColonPath(model + "/large_intestine_path.jsn");
    const std::vector<wvc::ScorePoint> path = pathOf(study);
    ASSERT_GE(path.size(), 10u);
    const double within = wvc::PhantomScore::coverage(expert, path, 5.0);
    const double toRectum = wvc::PhantomScore::distance(path.front(), expert.front());
    const double toCecum = wvc::PhantomScore::distance(path.front(), expert.back());
    std::cout << "colon model 1.6 mm: " << within << " of the expert path within 5 mm, start "
              << toRectum << " mm from its rectum end, " << toCecum << " mm from its cecum\n";
    EXPECT_GE(within, kMinCoverage) << "expert path within 5 mm of ours";
    EXPECT_LT(toRectum, toCecum) << "rectum first";
}
