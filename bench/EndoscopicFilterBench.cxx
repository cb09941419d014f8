/// @file EndoscopicFilterBench.cxx
/// @brief `wvc-bench endoscopic-filter --study DIR [--frames N] [--repeat R]`: what the wall
/// smoothing (issue 18) costs. The filtered copy of the study's CT for each preset (the time
/// EndoscopicScene spends once when it is made or the preset changes: copy, Gaussian, lumen
/// clamp); then ms per endoscopic frame at 480x480 along a fly-through with the filter off
/// and with the default preset, frame by frame in turn, and their ratio.

#include "BenchRegistry.h"

#include "wvc/cli/CommandLine.h"
#include "wvc/core/Error.h"
#include "wvc/rendering/EndoscopicScene.h"
#include "wvc/study/StudyFolder.h"

#include <vtkImageData.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace {

const char* const kUsage =
    "usage: wvc-bench endoscopic-filter --study DIR [--frames N] [--repeat R]";

/// @brief The command line of `wvc-bench endoscopic-filter`.
struct FilterBenchOptions {
    std::string studyDir;
    int frames = 20;
    int repeat = 3;
    bool help = false;
};

FilterBenchOptions parseOptions(int argc, char** argv) {
    FilterBenchOptions o;
    CLI::App app("wvc-bench endoscopic-filter");
    wvc::cli::configure(app);
    app.add_option("--study", o.studyDir);
    app.add_option("--frames", o.frames)->check(CLI::Range(1, 100000));
    app.add_option("--repeat", o.repeat)->check(CLI::Range(1, 100));
    wvc::cli::Wording w;
    w.usage = kUsage;
    w.unknownOption = w.extraArgument = std::string("unknown option '%s'; ") + kUsage;
    w.missingValue = "option %s needs a value";
    if (!wvc::cli::parse(app, argc, argv, w)) {
        o.help = true;
        return o;
    }
    if (o.studyDir.empty())
        throw wvc::InputError(kUsage);
    return o;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Fastest and median of `repeat` filterings of the study's CT with `preset`.
void timeFilter(const wvc::Study& study, wvc::WallSmoothingPreset preset, int repeat) {
    std::vector<double> seconds;
    for (int r = 0; r < repeat; ++r) {
        const auto start = std::chrono::steady_clock::now();
        auto filtered = wvc::EndoscopicScene::smoothedCt(study.ct, study.distance, preset);
        seconds.push_back(secondsSince(start));
    }
    std::sort(seconds.begin(), seconds.end());
    std::printf("  %-9s filter fastest %.3f s, median %.3f s of %d\n",
                wvc::wallSmoothingPresetName(preset), seconds.front(), seconds[seconds.size() / 2],
                repeat);
}

/// @brief One preset's scene in its own 480x480 off-screen window.
struct FilterView {
    std::unique_ptr<wvc::EndoscopicScene> scene;
    vtkSmartPointer<vtkRenderWindow> window;
    double totalMs = 0.0;
};

FilterView makeView(const wvc::Study& study, wvc::WallSmoothingPreset preset, int side) {
    FilterView v{std::make_unique<wvc::EndoscopicScene>(
                     study, wvc::EndoscopicScene::MapperKind::Wvc, preset),
                 vtkSmartPointer<vtkRenderWindow>::New()};
    v.window->SetOffScreenRendering(1);
    v.window->SetMultiSamples(0);
    v.window->SetSize(side, side);
    v.window->AddRenderer(v.scene->renderer());
    return v;
}

double renderMs(FilterView& v, int cameraIndex) {
    wvc::NavigationState state;
    state.cameraIndex = cameraIndex;
    v.scene->setNavigation(state);
    const auto start = std::chrono::steady_clock::now();
    v.window->Render();
    v.window->WaitForCompletion();
    return 1000.0 * secondsSince(start);
}

void timeFrames(const wvc::Study& study, int frames) {
    constexpr int kSide = 480;
    std::vector<FilterView> views;
    views.push_back(makeView(study, wvc::WallSmoothingPreset::Off, kSide));
    views.push_back(makeView(study, wvc::WallSmoothingPreset::Standard, kSide));
    const int count = int(study.path.size());
    for (FilterView& v : views)
        renderMs(v, 0); // textures uploaded outside the timing
    for (int f = 0; f < frames; ++f) {
        const int index = int((long long)f * std::max(0, count - 1) / frames);
        for (FilterView& v : views)
            v.totalMs += renderMs(v, index);
    }
    const double off = views[0].totalMs / frames, standard = views[1].totalMs / frames;
    std::printf("endoscopic frames at %dx%d, %d frames along the path, in turn:\n", kSide, kSide,
                frames);
    std::printf("  filter off      %.1f ms per frame\n", off);
    std::printf("  standard        %.1f ms per frame (ratio %.3f)\n", standard, standard / off);
}

int runFilterBench(int argc, char** argv) {
    const FilterBenchOptions o = parseOptions(argc, argv);
    if (o.help)
        return 0;
    const wvc::Study study = wvc::StudyFolder::read(o.studyDir);
    int dims[3];
    study.ct->GetDimensions(dims);
    std::printf("wall smoothing of %s: %dx%dx%d CT, %u threads\n", o.studyDir.c_str(), dims[0],
                dims[1], dims[2], std::thread::hardware_concurrency());
    for (int p = 1; p < wvc::kWallSmoothingPresetCount; ++p)
        timeFilter(study, static_cast<wvc::WallSmoothingPreset>(p), o.repeat);
    timeFrames(study, o.frames);
    return 0;
}

} // namespace

WVC_BENCH("endoscopic-filter",
          "the wall smoothing: filter seconds per preset, and ms per frame off vs standard",
          runFilterBench);
