/// @file ComposeBench.cxx
/// @brief `wvc-bench compose --study DIR [--frames N]`: ms per composed frame (six views and
/// their overlays, StudyFrameSource) along a fly-through, full 480x576 and half 240x288 with
/// the endoscopic and the overview as main view, side by side in one run; render and compose
/// time apart.

#include "BenchOptions.h"
#include "BenchRegistry.h"

#include "wvc/core/Error.h"
#include "wvc/rendering/StudyFrameSource.h"
#include "wvc/study/StudyFolder.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>

namespace {

int runComposeBench(int argc, char** argv) {
    try {
        const wvc::bench::ComposeBenchOptions o =
            wvc::bench::parseComposeBenchOptions(std::vector<std::string>(argv + 1, argv + argc));
        if (o.help) // the usage was printed
            return 0;
        const wvc::Study study = wvc::StudyFolder::read(o.studyDir);
        wvc::StudyFrameSource source(study);
        const int count = source.cameraCount();
        const int stride = std::max(1, count / (o.frames + 1));
        wvc::NavigationState warm;
        source.render(warm, wvc::FrameSize::Full, wvc::ViewType::Endoscopic); // shaders, textures
        std::printf("%-6s %-11s %7s %10s %11s %10s\n", "size", "main", "frames", "render ms",
                    "compose ms", "fps");
        for (wvc::FrameSize size : {wvc::FrameSize::Full, wvc::FrameSize::Half})
            for (wvc::ViewType main : {wvc::ViewType::Endoscopic, wvc::ViewType::Overview}) {
                double renderMs = 0.0, composeMs = 0.0;
                wvc::NavigationState s;
                for (int f = 0; f < o.frames; ++f) {
                    s.cameraIndex = std::min(count - 1, (f + 1) * stride);
                    const wvc::ComposedFrame frame = source.render(s, size, main);
                    renderMs += frame.renderMs;
                    composeMs += frame.composeMs;
                }
                const double perFrame = (renderMs + composeMs) / o.frames;
                std::printf("%-6s %-11s %7d %10.1f %11.2f %10.1f\n",
                            size == wvc::FrameSize::Full ? "full" : "half", wvc::viewTypeName(main),
                            o.frames, renderMs / o.frames, composeMs / o.frames,
                            1000.0 / std::max(perFrame, 1e-6));
            }
        return 0;
    } catch (const wvc::Error& e) {
        std::cerr << "wvc-bench compose: " << e.what() << "\n";
        return e.exitCode();
    }
}

} // namespace

WVC_BENCH("compose", "ms per composed frame (six views + overlays), full and half",
          runComposeBench);
