/// @file test_centerline_phantom.cxx
/// @brief Centerline scored against ground truth: the synthetic phantom's true lumen (its
/// true centerline) and the voxelized real colon model (its expert path).

#include "CenterlineScore.h"

#include "wvc/phantom/Phantom.h"
#include "wvc/study/CenterlineExtractor.h"
#include "wvc/study/DistanceField.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace {

using wvc::test::CenterlineScore;
using wvc::test::Point;
const std::array<double, 9> kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};

std::vector<Point> centerlineOf(vtkImageData* lumen) {
    const std::vector<float> distance = wvc::DistanceField::computeMm(lumen);
    const auto result = wvc::CenterlineExtractor::extract(lumen, distance, kIdentity, {});
    std::vector<Point> points;
    for (const auto& p : result.points)
        points.push_back(p.xyzMm);
    return points;
}

void scoreOnPhantom(std::uint32_t seed) {
    wvc::PhantomOptions options;
    options.size = wvc::PhantomSize::Medium;
    options.seed = seed;
    const wvc::Phantom phantom = wvc::generatePhantom(options);
    const std::vector<Point>& truth = phantom.truth.centerlineMm;
    ASSERT_GE(truth.size(), 2u);
    const std::vector<Point> ours = centerlineOf(phantom.truth.trueLumen);
    ASSERT_GE(ours.size(), 2u);
    const auto [mean, max] = CenterlineScore::meanMax(ours, truth);
    const double coverage = CenterlineScore::coverage(truth, ours, 5.0);
    const double startError = CenterlineScore::distance(ours.front(), truth.front());
    std::cout << "[ phantom seed " << seed << " ] mean " << mean << " mm, max " << max
              << " mm, coverage " << coverage << ", length " << CenterlineScore::length(ours)
              << " of " << CenterlineScore::length(truth) << " mm, start " << startError
              << " mm from the true rectum end\n";
    EXPECT_LE(mean, 1.5);
    EXPECT_LE(max, 5.0);
    EXPECT_GE(coverage, 0.95);
    EXPECT_LT(startError, 10.0); // rectum first
    EXPECT_LT(CenterlineScore::distance(ours.back(), truth.back()), 10.0);
}

TEST(CenterlinePhantom, MediumPhantomTrueLumenMatchesTheTrueCenterline) {
    scoreOnPhantom(1);
}

std::filesystem::path sharedData() {
    const char* env = std::getenv("WVC_SHARED_DATA");
    return env ? std::filesystem::path(env) : std::filesystem::path();
}

std::vector<Point> readExpertPath(const std::filesystem::path& file) {
    std::ifstream in(file);
    const nlohmann::json json = nlohmann::json::parse(in);
    std::vector<Point> points;
    for (const auto& p : json.at("points"))
        points.push_back({p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()});
    return points;
}

TEST(CenterlinePhantom, VoxelizedRealColonFollowsTheExpertPath) {
    const std::filesystem::path folder = sharedData() / "colon-model";
    if (sharedData().empty() || !std::filesystem::exists(folder / "large_intestine_20k.vtk"))
        GTEST_SKIP() << "shared data missing: " << folder << " (set WVC_SHARED_DATA)";
    auto reader = vtkSmartPointer<vtkPolyDataReader>::New();
    reader->SetFileName((folder / "large_intestine_20k.vtk").string().c_str());
    reader->Update();
    const wvc::Phantom model = wvc::voxelizeColonSurface(reader->GetOutput(), 1.0);
    const std::vector<Point> expert = readExpertPath(folder / "large_intestine_path.jsn");
    ASSERT_GE(expert.size(), 2u);
    const std::vector<Point> ours = centerlineOf(model.truth.trueLumen);
    const double best90 = CenterlineScore::bestFractionMean(expert, ours, 0.90);
    const double coverage = CenterlineScore::coverage(expert, ours, 5.0);
    const auto [mean, max] = CenterlineScore::meanMax(ours, expert);
    // The expert path runs anus to appendix; the model's z axis points up (anus lowest), so
    // "rectum first" must pick the anus end.
    const double startError = CenterlineScore::distance(ours.front(), expert.front());
    std::cout << "[ colon model ] mean over the best 90% of the expert length " << best90
              << " mm, expert length within 5 mm " << coverage << ", ours->expert mean " << mean
              << " max " << max << " mm, start " << startError << " mm from the anus, end "
              << CenterlineScore::distance(ours.back(), expert.back())
              << " mm from the appendix tip\n";
    EXPECT_LE(best90, 3.0);
    EXPECT_LT(startError, 20.0);
}

} // namespace
