/// @file CorrectionsBench.cxx
/// @brief `wvc-bench corrections [--size full|medium|small] [--seed N]`: the radiologist's
/// correction round trip on a phantom with a stomach and kissing loops (include the dropped
/// stomach, add a waypoint, undo), each re-run timed by stage beside the preparation itself.
/// As in the workstation, the re-runs share a CorrectionsCache warmed before the first edit
/// (timed on its own line): each transforms the distances only around its edit and routes
/// only the pieces it changed. A first row without the cache shows what that saves.

#include "BenchRegistry.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"
#include "wvc/corrections/CorrectionHistory.h"
#include "wvc/corrections/CorrectionsApplier.h"
#include "wvc/corrections/CorrectionsCache.h"
#include "wvc/phantom/Phantom.h"
#include "wvc/study/StudyPreparation.h"

#include <algorithm>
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
    std::printf("%-26s %6.2f %8.2f %5.2f %10.2f %7.2f %7.2f %5d/%-3d %9lld %7.1f %6.3f\n", edit,
                at("lumen"), at("distance"), o.distanceShare, at("centerline"), at("surface"),
                seconds, o.piecesReused, o.piecesReused + o.piecesRouted, study.info.lumenVoxels,
                study.info.centerlineLengthMm, study.info.pathLumenCoverage);
}

double applyTimed(wvc::Study& study, const wvc::Corrections& c, wvc::CorrectionOutcome& o,
                  wvc::CorrectionsCache* cache) {
    const auto start = Clock::now();
    o = wvc::CorrectionsApplier::apply(study, c, wvc::CorrectionsApplier::Options{}, {}, cache);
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
    std::printf("%-26s %6s %8s %5s %10s %7s %7s %9s %9s %7s %6s\n", "edit", "lumen", "distance",
                "share", "centerline", "surface", "total s", "kept", "lumen vx", "path mm",
                "reach");
    wvc::CorrectionHistory history;
    wvc::CorrectionOutcome o;
    if (stomach) {
        // Without the cache: what every re-run cost before it, for comparison.
        wvc::Study uncached = study;
        history.include(stomach);
        printRow("include (no cache)", uncached, o,
                 applyTimed(uncached, history.current(), o, nullptr));
        history.undo();
    }
    wvc::CorrectionsCache cache;
    auto warmStart = Clock::now();
    wvc::CorrectionsApplier::warm(study, history.current(), cache,
                                  wvc::CorrectionsApplier::Options{});
    std::printf("%-26s %.2f s (in the background when a correction tool is first picked)\n",
                "warm-up", std::chrono::duration<double>(Clock::now() - warmStart).count());
    double slowest = 0;
    const auto row = [&](const char* edit) {
        const double seconds = applyTimed(study, history.current(), o, &cache);
        slowest = std::max(slowest, seconds);
        printRow(edit, study, o, seconds);
    };
    if (stomach) {
        history.include(stomach);
        row("include the stomach");
    }
    // A waypoint half way along the true path (the phantom's truth).
    const auto& truth = phantom.truth.centerlineMm;
    history.addWaypoint(truth[truth.size() / 2]);
    row("add a waypoint");
    history.undo();
    row("undo");
    history.undo();
    row("undo (as prepared)");
    std::printf("slowest correction re-run: %.2f s (%.0f%% of the preparation's time)\n", slowest,
                prepareS > 0 ? 100.0 * slowest / prepareS : 0.0);
    return 0;
}

} // namespace

WVC_BENCH("corrections",
          "the correction round trip (include, waypoint, undo) re-run by stage beside the "
          "preparation",
          runCorrectionsBench);
