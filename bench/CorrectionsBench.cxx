/// @file CorrectionsBench.cxx
/// @brief `wvc-bench corrections [--size full|medium|small] [--seed N]`: the radiologist's
/// correction round trip on a phantom with a stomach and kissing loops (include the dropped
/// stomach, add a waypoint, undo), each re-run timed by stage beside the preparation itself.

#include "BenchRegistry.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"
#include "wvc/corrections/CorrectionHistory.h"
#include "wvc/corrections/CorrectionsApplier.h"
#include "wvc/phantom/Phantom.h"
#include "wvc/study/StudyPreparation.h"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

const char* const kUsage = "usage: wvc-bench corrections [--size full|medium|small] [--seed N]";

struct CorrectionsArgs {
    wvc::PhantomSize size = wvc::PhantomSize::Full;
    unsigned seed = 1;
};

CorrectionsArgs parseArgs(int argc, char** argv, bool& help) {
    CorrectionsArgs a;
    std::string size = "full";
    CLI::App app("wvc-bench corrections");
    wvc::cli::configure(app);
    app.add_option("--size", size);
    app.add_option("--seed", a.seed);
    wvc::cli::Wording w;
    w.usage = kUsage;
    w.suffix = std::string("; ") + kUsage;
    help = !wvc::cli::parse(app, std::vector<std::string>(argv + 1, argv + argc), w);
    a.size = wvc::parsePhantomSize(size);
    return a;
}

void printRow(const char* edit, const wvc::Study& study, const wvc::CorrectionOutcome& o,
              double seconds) {
    const auto at = [&](const char* k) {
        const auto it = o.timingsS.find(k);
        return it == o.timingsS.end() ? 0.0 : it->second;
    };
    std::printf("%-22s %7.2f %9.2f %11.2f %8.2f %8.2f %9lld %7.1f %6.3f\n", edit, at("lumen"),
                at("distance"), at("centerline"), at("surface"), seconds, study.info.lumenVoxels,
                study.info.centerlineLengthMm, study.info.pathLumenCoverage);
}

double applyTimed(wvc::Study& study, const wvc::Corrections& c, wvc::CorrectionOutcome& o) {
    const auto start = Clock::now();
    o = wvc::CorrectionsApplier::apply(study, c);
    return std::chrono::duration<double>(Clock::now() - start).count();
}

int runCorrectionsBench(int argc, char** argv) {
    bool help = false;
    const CorrectionsArgs a = parseArgs(argc, argv, help);
    if (help)
        return 0;
    wvc::PhantomOptions options;
    options.size = a.size;
    options.seed = a.seed;
    options.hard.stomach = true;
    options.hard.kissing = true;
    const wvc::Phantom phantom = wvc::generatePhantom(options);
    wvc::LoadedVolume volume;
    volume.ct = phantom.ct;
    volume.description = "phantom";
    const auto start = Clock::now();
    wvc::Study study = wvc::prepareLoadedStudy(volume, wvc::PreparationOptions{});
    const double prepareS = std::chrono::duration<double>(Clock::now() - start).count();
    int stomach = 0;
    for (const wvc::StudyRegion& r : study.info.regions)
        if (r.kind == "stomach" && !r.kept)
            stomach = r.id;
    const auto& d = phantom.truth.dims;
    std::printf("%s phantom (%dx%dx%d), seed %u, stomach and kissing loops: preparation %.2f s "
                "(%zu regions, stomach region %d)\n",
                wvc::phantomSizeName(a.size), d[0], d[1], d[2], a.seed, prepareS,
                study.info.regions.size(), stomach);
    std::printf("%-22s %7s %9s %11s %8s %8s %9s %7s %6s\n", "edit", "lumen", "distance",
                "centerline", "surface", "total s", "lumen vx", "path mm", "reach");
    wvc::CorrectionHistory history;
    wvc::CorrectionOutcome o;
    if (stomach) {
        history.include(stomach);
        printRow("include the stomach", study, o, applyTimed(study, history.current(), o));
    }
    // A waypoint half way along the true path (the phantom's truth).
    const auto& truth = phantom.truth.centerlineMm;
    history.addWaypoint(truth[truth.size() / 2]);
    printRow("add a waypoint", study, o, applyTimed(study, history.current(), o));
    history.undo();
    printRow("undo", study, o, applyTimed(study, history.current(), o));
    history.undo();
    printRow("undo (as prepared)", study, o, applyTimed(study, history.current(), o));
    std::printf("a correction re-runs distance field, centerline and surface: %.0f%% of the "
                "preparation's time\n",
                prepareS > 0 ? 100.0 *
                                   (o.timingsS["lumen"] + o.timingsS["distance"] +
                                    o.timingsS["centerline"] + o.timingsS["surface"]) /
                                   prepareS
                             : 0.0);
    return 0;
}

} // namespace

WVC_BENCH("corrections",
          "the correction round trip (include, waypoint, undo) re-run by stage beside the "
          "preparation",
          runCorrectionsBench);
