/// @file PaperBench.cxx
/// @brief `wvc-bench paper --study DIR -o OUT [--profile paper|80211b|80211n|pda] [--quick]
/// [--frames N]`: the paper's experiments (section 7) side by side in one run, through the
/// real server, a simulated link and real headless clients; writes results.json, report.md
/// and PNG plots.

#include "BenchRegistry.h"
#include "PaperBenchExperiments.h"

#include "wvc/core/AtomicFile.h"
#include "wvc/core/Error.h"
#include "wvc/rendering/StudyFrameSource.h"
#include "wvc/study/StudyFolder.h"

#include <QGuiApplication>

#include <vtkNew.h>
#include <vtkRenderWindow.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

namespace wvc::bench {
namespace {

std::string firstLine(const std::string& command) {
    std::string out;
    if (FILE* p = ::popen(command.c_str(), "r")) {
        char buf[512];
        if (std::fgets(buf, sizeof buf, p))
            out = buf;
        ::pclose(p);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r'))
        out.pop_back();
    return out;
}

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            return colon == std::string::npos ? line : line.substr(colon + 2);
        }
    return "unknown";
}

/// The OpenGL renderer string, from a small offscreen window on the render thread.
std::string glRenderer(PaperHarness& h) {
    std::string renderer = "unknown";
    h.onSource([&](CachedFrameSource&) {
        vtkNew<vtkRenderWindow> window;
        window->SetOffScreenRendering(1);
        window->SetSize(8, 8);
        window->Render();
        const std::string caps = window->ReportCapabilities();
        const auto at = caps.find("OpenGL renderer string:");
        if (at != std::string::npos) {
            const auto end = caps.find('\n', at);
            renderer = caps.substr(at + 24, end == std::string::npos ? end : end - at - 24);
        }
    });
    return renderer;
}

nlohmann::json machine(PaperHarness& h) {
    std::string rev = firstLine("git rev-parse HEAD 2>/dev/null");
    if (rev.empty() && std::getenv("WVC_SOURCE_DIR"))
        rev = firstLine(std::string("git -C '") + std::getenv("WVC_SOURCE_DIR") +
                        "' rev-parse HEAD 2>/dev/null");
    if (rev.empty()) // the source tree this file was compiled from
        rev = firstLine("git -C '" + std::filesystem::path(__FILE__).parent_path().string() +
                        "' rev-parse HEAD 2>/dev/null");
    return {{"cpu", cpuModel()},
            {"cores", std::thread::hardware_concurrency()},
            {"gl_renderer", glRenderer(h)},
            {"load_average", firstLine("cat /proc/loadavg")},
            {"git_revision", rev.empty() ? "unknown" : rev}};
}

template <class Fn> void stage(nlohmann::json& results, const char* name, Fn fn) {
    std::cerr << "wvc-bench paper: " << name << "\n";
    const double t0 = paperNowS();
    results[name] = fn();
    results[name]["wall_s"] = paperNowS() - t0;
}

int runPaper(int argc, char** argv) {
    const PaperOptions o = parsePaperOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (o.help) // the usage was printed
        return 0;
    if (!std::getenv("QT_QPA_PLATFORM"))
        ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
    int qargc = 1;
    char* qargv[] = {argv[0], nullptr};
    QGuiApplication app(qargc, qargv); // plots use QPainter on QImage
    const Study study = StudyFolder::read(o.studyDir);
    std::filesystem::create_directories(o.outDir);
    const LinkProfile profile = *linkProfile(o.profileName);
    PaperHarness h([&study] { return std::make_unique<StudyFrameSource>(study); }, o.samples,
                   profile);
    nlohmann::json results;
    results["profile"] = {{"name", profile.name},
                          {"bytes_per_s", profile.bytesPerSecond},
                          {"burst_bytes", profile.burstBytes},
                          {"one_way_delay_s", profile.oneWayDelayS},
                          {"jitter_s", profile.jitterS},
                          {"device_frame_s", profile.deviceFrameS}};
    results["quick"] = o.quick;
    results["cached_samples"] = o.samples;
    results["machine"] = machine(h);
    stage(results, "fig8_codecs", [&] { return runCodecExperiment(h, o); });
    stage(results, "table1_separation", [&] { return runSeparationExperiment(h, o); });
    stage(results, "series", [&] { return runSeriesExperiment(h, o); });
    stage(results, "pipeline", [&] { return runPipelineExperiment(h, o); });
    stage(results, "latency_sweep", [&] { return runLatencySweep(h, o); });
    stage(results, "separation_sweep", [&] { return runSeparationSweep(h, o); });
    stage(results, "table3_drags", [&] { return runDragExperiment(h, o); });
    stage(results, "live_series", [&] { return runLiveSeriesExperiment(h, o); });
    stage(results, "table4_render", [&] { return runRenderExperiment(h, o); });
    const LinkStats link = h.linkStats();
    results["link"] = {{"bytes_to_server", link.bytesToServer},
                       {"bytes_to_client", link.bytesToClient},
                       {"connections", link.connections},
                       {"max_pacer_excess_bytes", link.maxExcessBytes}};
    results["plots"] = writePaperPlots(results, o.outDir);
    writeFileAtomically((std::filesystem::path(o.outDir) / "results.json").string(),
                        results.dump(2) + "\n");
    writePaperReport(results, o);
    std::cout << "wrote " << o.outDir << "/results.json and report.md\n";
    return 0;
}

} // namespace
} // namespace wvc::bench

WVC_BENCH("paper", "the paper's experiments (section 7) through server, link and clients",
          wvc::bench::runPaper);
