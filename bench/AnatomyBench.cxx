/// @file AnatomyBench.cxx
/// @brief `wvc-bench anatomy`: each hard-case phantom (and all combined) through the real
/// preparation, scored against its ground truth; the voxelized real colon model against its
/// expert path. Prints one row per case and, with -o, projections to look at.

#include "AnatomyPictures.h"
#include "BenchRegistry.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"
#include "wvc/phantom/Phantom.h"
#include "wvc/phantom/PhantomScore.h"
#include "wvc/study/StudyPreparation.h"

#include <QGuiApplication>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace {

using Clock = std::chrono::steady_clock;

const char* const kUsage =
    "usage: wvc-bench anatomy [--size full|medium|small] [--seed N] [--cases LIST]\n"
    "                         [--colon-model SURFACE.vtk --expert-path PATH.jsn\n"
    "                          [--spacings 0.8,1.6]] [-o OUT_DIR]\n"
    "LIST: comma-separated from plain, submerged, kissing, stomach, oral-contrast, collapsed,\n"
    "tangled-sigmoid, rectal-tube, table, all (every hard case at once); default: each of\n"
    "them. Prints one row per case; -o writes coronal and sagittal projections per case.";

/// @brief The bench's command line.
struct AnatomyArgs {
    wvc::PhantomSize size = wvc::PhantomSize::Medium;
    std::uint32_t seed = 1;
    std::vector<std::string> cases;
    std::string colonModel, expertPath, outDir;
    std::vector<double> spacings{0.8, 1.6};
};

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty())
            items.push_back(item);
    return items;
}

AnatomyArgs parseArgs(int argc, char** argv, bool& help) {
    AnatomyArgs a;
    std::string size, cases, spacings;
    CLI::App app("wvc-bench anatomy");
    wvc::cli::configure(app);
    app.add_option("--size", size);
    app.add_option("--seed", a.seed);
    app.add_option("--cases", cases);
    app.add_option("--colon-model", a.colonModel);
    app.add_option("--expert-path", a.expertPath);
    app.add_option("--spacings", spacings);
    app.add_option("-o,--output", a.outDir);
    wvc::cli::Wording wording;
    wording.usage = kUsage;
    help = !wvc::cli::parse(app, argc, argv, wording);
    if (!size.empty())
        a.size = wvc::parsePhantomSize(size);
    a.cases = splitList(cases.empty() ? "plain,submerged,kissing,stomach,oral-contrast,collapsed,"
                                        "tangled-sigmoid,rectal-tube,table,all"
                                      : cases);
    if (!spacings.empty()) {
        a.spacings.clear();
        for (const std::string& s : splitList(spacings))
            a.spacings.push_back(std::stod(s));
    }
    if (a.colonModel.empty() != a.expertPath.empty())
        throw wvc::InputError("--colon-model and --expert-path go together");
    return a;
}

wvc::PhantomHardCases hardCasesOf(const std::string& name) {
    wvc::PhantomHardCases h;
    if (name == "all")
        return wvc::PhantomHardCases::all();
    bool* flag = name == "submerged"         ? &h.submerged
                 : name == "kissing"         ? &h.kissing
                 : name == "stomach"         ? &h.stomach
                 : name == "oral-contrast"   ? &h.oralContrast
                 : name == "collapsed"       ? &h.collapsed
                 : name == "tangled-sigmoid" ? &h.tangledSigmoid
                 : name == "rectal-tube"     ? &h.rectalTube
                 : name == "table"           ? &h.table
                                             : nullptr;
    if (flag)
        *flag = true;
    else if (name != "plain")
        throw wvc::InputError("unknown case '" + name + "' (" + kUsage + ")");
    return h;
}

std::vector<wvc::ScorePoint> pathOf(const wvc::Study& study) {
    std::vector<wvc::ScorePoint> path;
    for (const wvc::CenterlinePoint& p : study.path)
        path.push_back(p.xyzMm);
    return path;
}

/// Prepares a phantom in memory as wvc-prepare would a file of it.
wvc::Study prepare(const wvc::Phantom& phantom, double& seconds) {
    wvc::LoadedVolume volume;
    volume.ct = phantom.ct;
    volume.description = "phantom";
    const auto start = Clock::now();
    wvc::Study study = wvc::prepareLoadedStudy(volume, wvc::PreparationOptions{});
    seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return study;
}

void printNotes(const wvc::Study& study) {
    std::printf("    stages:");
    for (const auto& [stage, seconds] : study.info.timingsS)
        std::printf(" %s %.2f s", stage.c_str(), seconds);
    std::printf("; path_lumen_coverage %.3f\n", study.info.pathLumenCoverage);
    for (const std::string& note : study.info.notes)
        std::printf("    note: %s\n", note.c_str());
}

void runCase(const AnatomyArgs& a, const std::string& name) {
    wvc::PhantomOptions options;
    options.size = a.size;
    options.seed = a.seed;
    options.hard = hardCasesOf(name);
    const wvc::Phantom phantom = wvc::generatePhantom(options);
    double seconds = 0;
    wvc::Study study;
    try {
        study = prepare(phantom, seconds);
    } catch (const wvc::Error& e) {
        std::printf("%-16s preparation failed: %s\n", name.c_str(), e.what());
        return;
    }
    const auto path = pathOf(study);
    const wvc::PhantomScoreCard c = wvc::PhantomScore::score(phantom.truth, path, study.lumen);
    std::printf("%-16s %6.1f%% %6.2f %5s %6.3f %7.1f %8lld %8lld %6lld %6lld %6.2f\n", name.c_str(),
                100 * c.pathCoverage, c.meanDistanceMm, c.rectumFirst ? "yes" : "no", c.lumenDice,
                c.outsideLumenMm, c.stomachVoxels, c.contrastVoxels, c.catheterVoxels,
                c.tableVoxels, seconds);
    printNotes(study);
    if (!a.outDir.empty())
        wvc::bench::AnatomyPictures::write(a.outDir + "/" + name, study.lumen,
                                           phantom.truth.trueLumen, phantom.truth.distractors,
                                           phantom.truth.centerlineMm, path);
}

void runColonModel(const AnatomyArgs& a) {
    const auto surface = wvc::readColonSurface(a.colonModel);
    const std::vector<wvc::ScorePoint> expert = wvc::readColonPath(a.expertPath);
    std::printf("\ncolon model %s against its expert path (%zu points)\n", a.colonModel.c_str(),
                expert.size());
    std::printf("%-9s %-13s %9s %8s %9s %9s %7s\n", "spacing", "grid", "within5", "mean mm",
                "start mm", "rectum", "prep s");
    for (double spacing : a.spacings) {
        const wvc::Phantom model = wvc::voxelizeColonSurface(surface, spacing, 512);
        double seconds = 0;
        const wvc::Study study = prepare(model, seconds);
        const auto path = pathOf(study);
        const double within = wvc::PhantomScore::coverage(expert, path, 5.0);
        const double start = wvc::PhantomScore::distance(path.front(), expert.front());
        const double toEnd = wvc::PhantomScore::distance(path.front(), expert.back());
        const auto& d = model.truth.dims;
        std::printf("%-9.2f %4dx%4dx%4d %8.1f%% %8.2f %9.1f %9s %7.2f\n", spacing, d[0], d[1], d[2],
                    100 * within, wvc::PhantomScore::meanDistance(path, expert), start,
                    start < toEnd && start < 25 ? "first" : "NOT", seconds);
        printNotes(study);
        if (!a.outDir.empty()) {
            char stem[64];
            std::snprintf(stem, sizeof stem, "/colon_model_%.1fmm", spacing);
            wvc::bench::AnatomyPictures::write(a.outDir + stem, study.lumen, model.truth.trueLumen,
                                               nullptr, expert, path);
        }
    }
}

int runAnatomyBench(int argc, char** argv) {
    bool help = false;
    const AnatomyArgs a = parseArgs(argc, argv, help);
    if (help)
        return 0;
    int qtArgc = 1;
    char qtName[] = "wvc-bench";
    char* qtArgv[] = {qtName, nullptr};
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(qtArgc, qtArgv); // QPainter on the pictures
    if (!a.outDir.empty())
        std::filesystem::create_directories(a.outDir);
    std::printf("%s phantom, seed %u, through the real preparation\n", wvc::phantomSizeName(a.size),
                a.seed);
    std::printf("%-16s %7s %6s %5s %6s %7s %8s %8s %6s %6s %6s\n", "case", "cover5", "mean", "rect",
                "dice", "out mm", "stomach", "contrast", "tube", "table", "prep s");
    for (const std::string& name : a.cases)
        runCase(a, name);
    if (!a.colonModel.empty())
        runColonModel(a);
    return 0;
}

} // namespace

WVC_BENCH("anatomy",
          "hard-case phantoms and the real colon model through preparation, scored on truth",
          runAnatomyBench);
