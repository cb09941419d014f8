/// @file EndoscopicBench.cxx
/// @brief `wvc-bench endoscopic --study DIR [--frames N] [--cpu-frames M] [--save DIR]
/// [--wvc-only]`: ms per
/// endoscopic frame along a fly-through at 480x480 and 240x240, side by side in one run, for the
/// wvc distance-field mapper with and without skipping, VTK's stock GPU ray caster and VTK's
/// fixed-point CPU ray caster (all with the same transfer function and sample distance).
/// `--wvc-only` leaves VTK's two mappers out (quick skipping measurements).

#include "BenchOptions.h"
#include "BenchRegistry.h"

#include "wvc/core/Error.h"
#include "wvc/rendering/EndoscopicScene.h"
#include "wvc/study/StudyFolder.h"

#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace {

using wvc::bench::EndoscopicBenchOptions;

/// @brief One measured configuration.
struct MapperRun {
    std::string name;
    int side = 0;
    int frames = 0;
    double msPerFrame = 0.0;
};

/// Camera indices of an N-frame fly-through spread over the whole path.
std::vector<int> flyThrough(int cameraCount, int frames) {
    std::vector<int> indices;
    for (int f = 0; f < frames; ++f)
        indices.push_back(int((long long)f * std::max(0, cameraCount - 1) / std::max(1, frames)));
    return indices;
}

enum class Config { WvcSkip, WvcNoSkip, VtkGpu, VtkCpu };

const char* configName(Config c) {
    switch (c) {
    case Config::WvcSkip:
        return "wvc, skipping";
    case Config::WvcNoSkip:
        return "wvc, no skipping";
    case Config::VtkGpu:
        return "VTK GPU (stock)";
    case Config::VtkCpu:
        return "VTK fixed-point CPU";
    }
    return "?";
}

std::unique_ptr<wvc::EndoscopicScene> makeScene(const wvc::Study& study, Config c) {
    using Kind = wvc::EndoscopicScene::MapperKind;
    const bool wvcMapper = c == Config::WvcSkip || c == Config::WvcNoSkip;
    auto scene =
        std::make_unique<wvc::EndoscopicScene>(study, wvcMapper ? Kind::Wvc : Kind::VtkStock);
    scene->setSkipping(c == Config::WvcSkip);
    if (c == Config::VtkCpu) {
        auto cpu = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
        cpu->SetInputData(study.ct);
        cpu->AutoAdjustSampleDistancesOff();
        cpu->LockSampleDistanceToInputSpacingOff();
        const double* s = study.ct->GetSpacing();
        cpu->SetSampleDistance(0.5 * std::min({s[0], s[1], s[2]})); // as EndoscopicScene
        cpu->SetImageSampleDistance(1.0);
        scene->volume()->SetMapper(cpu);
    }
    return scene;
}

/// @brief One configuration's scene in its own off-screen window.
struct BenchView {
    Config config;
    std::unique_ptr<wvc::EndoscopicScene> scene;
    vtkSmartPointer<vtkRenderWindow> window;
    double totalMs = 0.0;
    int frames = 0;
};

BenchView makeView(const wvc::Study& study, Config c, int side) {
    BenchView v{c, makeScene(study, c), vtkSmartPointer<vtkRenderWindow>::New()};
    v.window->SetOffScreenRendering(1);
    v.window->SetMultiSamples(0);
    v.window->SetSize(side, side);
    v.window->AddRenderer(v.scene->renderer());
    return v;
}

double renderMs(BenchView& v, int cameraIndex) {
    wvc::NavigationState state;
    state.cameraIndex = cameraIndex;
    v.scene->setNavigation(state);
    const auto start = std::chrono::steady_clock::now();
    v.window->Render();
    v.window->WaitForCompletion();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

std::vector<unsigned char> pixels(vtkRenderWindow* window) {
    const int* size = window->GetSize();
    auto data = vtkSmartPointer<vtkUnsignedCharArray>::New();
    window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, data);
    const unsigned char* p = data->GetPointer(0);
    return std::vector<unsigned char>(p, p + data->GetNumberOfValues());
}

/// Mean over R, G, B of each channel's PSNR (paper Eq. 4/5); 99 dB for identical images.
double psnrRgb(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
    if (a.size() != b.size() || a.empty())
        return 0.0;
    double sum = 0.0;
    for (size_t c = 0; c < 3; ++c) {
        double mse = 0.0;
        for (size_t i = c; i < a.size(); i += 3)
            mse += (double(a[i]) - double(b[i])) * (double(a[i]) - double(b[i]));
        mse /= double(a.size() / 3);
        sum += mse > 0.0 ? std::min(99.0, 10.0 * std::log10(255.0 * 255.0 / mse)) : 99.0;
    }
    return sum / 3.0;
}

void savePng(BenchView& v, const std::string& dir, int side, const std::string& tag = "first") {
    auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
    grab->SetInput(v.window);
    grab->ReadFrontBufferOff();
    auto writer = vtkSmartPointer<vtkPNGWriter>::New();
    std::string name = configName(v.config);
    std::replace_if(
        name.begin(), name.end(), [](char ch) { return !std::isalnum(ch); }, '_');
    writer->SetFileName(
        (dir + "/" + name + "_" + std::to_string(side) + "_" + tag + ".png").c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
}

/// All configurations measured frame by frame in turn, so that a busy machine slows them
/// alike and the ratios stay fair. The CPU mapper renders only every few frames.
std::vector<MapperRun> measureSide(const wvc::Study& study, const EndoscopicBenchOptions& o,
                                   int side) {
    std::vector<BenchView> views;
    for (Config c : {Config::WvcSkip, Config::WvcNoSkip, Config::VtkGpu, Config::VtkCpu})
        if (!o.wvcOnly || c == Config::WvcSkip || c == Config::WvcNoSkip)
            views.push_back(makeView(study, c, side));
    const std::vector<int> path = flyThrough(int(study.path.size()), o.frames);
    for (auto& v : views) { // warm up: texture upload, shader compilation
        renderMs(v, path.front());
        if (!o.saveDir.empty())
            savePng(v, o.saveDir, side);
    }
    const int cpuEvery = std::max(1, o.frames / std::max(1, o.cpuFrames));
    double worstPsnr = 99.0;
    for (size_t f = 0; f < path.size(); ++f) {
        for (auto& v : views) {
            if (v.config == Config::VtkCpu && f % cpuEvery != 0)
                continue;
            v.totalMs += renderMs(v, path[f]);
            ++v.frames;
        }
        // Outside the timed renders: skipping must not change the image.
        const double psnr = psnrRgb(pixels(views[0].window), pixels(views[1].window));
        if (psnr < 40.0 && !o.saveDir.empty()) {
            savePng(views[0], o.saveDir, side, "frame" + std::to_string(path[f]));
            savePng(views[1], o.saveDir, side, "frame" + std::to_string(path[f]));
        }
        worstPsnr = std::min(worstPsnr, psnr);
    }
    std::printf(
        "  %dx%d: skip vs no-skip images, worst per-channel PSNR over %zu frames: %.1f dB\n", side,
        side, path.size(), worstPsnr);
    std::vector<MapperRun> runs;
    for (auto& v : views) {
        runs.push_back({configName(v.config), side, v.frames, v.totalMs / std::max(1, v.frames)});
        v.window->Finalize();
    }
    return runs;
}

void printRow(const MapperRun& r) {
    std::printf("  %-22s %4dx%-4d %4d frames %10.1f ms/frame %8.2f fps\n", r.name.c_str(), r.side,
                r.side, r.frames, r.msPerFrame, 1000.0 / r.msPerFrame);
}

int runEndoscopicBench(int argc, char** argv) {
    const EndoscopicBenchOptions o =
        wvc::bench::parseEndoscopicBenchOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (o.help) // the usage was printed
        return 0;
    const wvc::Study study = wvc::StudyFolder::read(o.studyDir);
    int dims[3];
    study.ct->GetDimensions(dims);
    std::printf("endoscopic view, study %s: %dx%dx%d voxels, %zu camera positions\n",
                o.studyDir.c_str(), dims[0], dims[1], dims[2], study.path.size());
    for (int side : {480, 240}) {
        const std::vector<MapperRun> runs = measureSide(study, o, side);
        for (const auto& r : runs)
            printRow(r);
        const double skip = runs[0].msPerFrame;
        std::printf("  ratios at %dx%d: skipping gain %.2fx (no skip / skip)", side, side,
                    runs[1].msPerFrame / skip);
        if (runs.size() == 4)
            std::printf(", wvc vs VTK GPU %.2fx, wvc vs VTK CPU %.2fx", runs[2].msPerFrame / skip,
                        runs[3].msPerFrame / skip);
        std::printf("\n");
    }
    return 0;
}

} // namespace

WVC_BENCH("endoscopic",
          "ms per endoscopic frame: wvc mapper with/without skipping, VTK GPU and CPU mappers",
          runEndoscopicBench);
