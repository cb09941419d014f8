// wvc-review: flies a prepared study's whole centerline with the endoscopic view (forward,
// then backward with --directions both, then every missed region with --missed) and writes
// OUT/coverage.json and OUT/overview_unseen.png. Needs a display, like wvc-render.
#include "ReviewFlight.h"
#include "ReviewOptions.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"
#include "wvc/rendering/RgbImagePng.h"
#include "wvc/study/StudyFolder.h"

#include <nlohmann/json.hpp>
#include <vtkLogger.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace {

nlohmann::json coverageJson(const wvc::ReviewResult& r) {
    nlohmann::json j;
    j["surface_area_mm2"] = r.surfaceAreaMm2;
    if (r.seenForward)
        j["seen_forward"] = *r.seenForward;
    if (r.seenBoth)
        j["seen_both"] = *r.seenBoth;
    if (r.seenAfterMissed)
        j["seen_after_missed"] = *r.seenAfterMissed;
    j["frames"] = r.frames();
    nlohmann::json patches = nlohmann::json::array();
    for (std::size_t i = 0; i < r.patches.size(); ++i) {
        const wvc::MissedRegion& p = r.patches[i];
        nlohmann::json patch = {{"area_mm2", p.areaMm2},
                                {"min_diameter_mm", p.minDiameterMm},
                                {"max_diameter_mm", p.maxDiameterMm},
                                {"center_mm", {p.centerMm.x, p.centerMm.y, p.centerMm.z}}};
        if (i < r.patchSeenAfterMissed.size())
            patch["seen_after_missed"] = r.patchSeenAfterMissed[i];
        patches.push_back(patch);
    }
    j["patches"] = patches;
    return j;
}

void run(const wvc::ReviewOptions& o) {
    const wvc::Study study = wvc::StudyFolder::read(o.studyDir);
    std::error_code ec;
    std::filesystem::create_directories(o.outDir, ec);
    if (!std::filesystem::is_directory(o.outDir))
        throw wvc::IoError("cannot create the output folder " + o.outDir);
    wvc::ReviewFlight flight(study, o);
    const wvc::ReviewResult result =
        flight.fly([](const std::string& line) { std::cout << line << std::endl; });
    const std::string coverage = (std::filesystem::path(o.outDir) / "coverage.json").string();
    wvc::writeFileAtomically(coverage, coverageJson(result).dump(2) + "\n");
    const std::string overview = (std::filesystem::path(o.outDir) / "overview_unseen.png").string();
    wvc::RgbImagePng::write(overview, flight.overviewUnseen());
    std::cout << "wrote " << coverage << " (" << result.frames() << " frames)\nwrote " << overview
              << std::endl;
}

} // namespace

int main(int argc, char** argv) {
    const char* vtkLog = std::getenv("WVC_VTK_LOG");
    if (!vtkLog || std::string(vtkLog) != "1")
        vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    try {
        const wvc::ReviewOptions options = wvc::ReviewOptions::parse(argc, argv);
        if (options.help)
            return 0;
        run(options);
        return 0;
    } catch (const wvc::Error& e) {
        std::cerr << "wvc-review: " << e.what() << "\n";
        return e.exitCode();
    } catch (const std::exception& e) {
        std::cerr << "wvc-review: internal error: " << e.what() << "\n";
        return 70;
    }
}
